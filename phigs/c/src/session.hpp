#pragma once
/// \file Internal: the C binding's PHIGS session, for the tests (which link the binding's objects
/// statically) to register throwing workstation types and read the C++ state behind a C call.
#include <phigs/phigs.h>
#include <phigs/phigs.hpp>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include <functional>

namespace phigs::c {

/// The session popen_phigs opened, or nullptr while PHIGS is closed.
Phigs* session() noexcept;

/// The workstation type names behind the binding's PHIGS_WS_TYPE_* values ("vtk-window",
/// "vtk-offscreen", "c-trace"); empty for an unknown value.
const char* workstationTypeName(int wsType) noexcept;

struct Store;
/// A view table entry as the binding gives it.
Pview_rep3 toCView(const ViewRepresentation3& view);
/// A pattern in `store` (reset first), as the binding gives it.
Ppat_rep* copyPattern(Store& store, const PatternRepresentation& pattern);

/// The binding's list convention: copy from `start` as many of `all` as the application's
/// `capacity` holds; 2201 when start is outside a non-empty list.
template <class T, class Out, class Convert>
ErrorCode copyRange(const std::vector<T>& all, int capacity, int start, Out* out, Pint* total, Convert convert) {
  if (total) *total = static_cast<Pint>(all.size());
  if (all.empty()) return ErrorCode::None;
  if (start < 0 || static_cast<std::size_t>(start) >= all.size()) return ErrorCode::StartIndexOutOfRange;
  if (capacity <= 0 || !out) return ErrorCode::None;
  const std::size_t n = std::min(static_cast<std::size_t>(capacity), all.size() - static_cast<std::size_t>(start));
  for (std::size_t i = 0; i < n; ++i) out[i] = convert(all[static_cast<std::size_t>(start) + i]);
  return ErrorCode::None;
}

/// A bundle as the binding gives it.
Pline_bundle toCBundle(const PolylineBundle& b);
Pmarker_bundle toCBundle(const PolymarkerBundle& b);
Ptext_bundle toCBundle(const TextBundle& b);
Pint_bundle toCBundle(const InteriorBundle& b);
Pedge_bundle toCBundle(const EdgeBundle& b);
/// The binding's PHIGS_WS_TYPE_* values, ascending (those this build has).
std::vector<Pint> workstationTypeValues();
/// The binding's list convention for a Pint_list: from `start` as many of `all` as `capacity`
/// holds; 2201 when start is outside a non-empty list.
ErrorCode copyIntegerList(const std::vector<int>& all, Pint capacity, Pint start, Pint_list* list, Pint* total);

/// For the binding's other files (binding_input.cpp): runs one non-inquiry function as every
/// binding function runs (PHIGS open or error 2, exceptions and malformed arguments become
/// errors, the errors go to the C handler with `function` after the body returned).
void runFunction(int function, const std::function<void(Phigs&)>& body);
/// Runs one inquiry: its error goes to *errorInd only.
void runInquiry(int* errorInd, const std::function<ErrorCode(Phigs&)>& body);
/// An error of the function running now, for the C handler.
void reportError(ErrorCode code);
/// A malformed list or NULL pointer argument: PHIGS_ERR_BAD_LIST.
[[noreturn]] void throwBadList();

/// A store: blocks of memory that one inquiry's result lives in, freed by the next use.
struct Store {
  std::vector<std::unique_ptr<std::max_align_t[]>> blocks;
  std::size_t bytes = 0;
  void reset() {
    blocks.clear();
    bytes = 0;
  }
  void* allocate(std::size_t size) {
    if (size == 0) return nullptr;
    const std::size_t n = (size + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
    blocks.push_back(std::make_unique<std::max_align_t[]>(n));
    bytes += size;
    return blocks.back().get();
  }
  template <class T>
  T* array(std::size_t count) {
    return static_cast<T*>(allocate(count * sizeof(T)));
  }
};

/// The store behind a Pstore handle, or nullptr for one pcreate_store did not make (or
/// pdel_store deleted): the inquiries then report 2203.
Store* liveStore(Pstore store);
/// Copies a filter into `store` (not reset) as a Pfilter.
Pfilter* copyFilter(Store& store, const Filter& filter);

}  // namespace phigs::c
