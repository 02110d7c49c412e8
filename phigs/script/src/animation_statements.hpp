#pragma once
// Private to phigs::script: the animation statements (TIME SENSOR, … INTERPOLATOR, … TARGET,
// ROUTE, APPLY ANIMATION), kept apart from the PHIGS functions' table in statements.cpp.
#include <phigs/script/statements.hpp>

#include <map>
#include <string>

namespace phigs::script {

void addAnimationStatements(std::map<std::string, StatementInfo>& table);

}  // namespace phigs::script
