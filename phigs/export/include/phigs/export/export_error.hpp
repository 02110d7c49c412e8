#pragma once
/// \file The one exception the exporters throw: what cannot be exported, said for the user.
#include <stdexcept>
#include <string>

namespace phigs::exporting {

/// A network that cannot be exported (an unknown structure, too many nodes).
class ExportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace phigs::exporting
