#include <phigs/traverser.hpp>
#include <phigs/phigs.hpp>

#include <gtest/gtest.h>

using namespace phigs;

TEST(Traverser, PlaceholderCompiles) { SUCCEED(); }
