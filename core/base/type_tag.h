// A unique address per C++ type, compared as a pointer: a cheap key for slots keyed by type
// (the session's caches, a model's options) where typeid comparisons would compare names.
#pragma once

namespace gdch {

/// The same address for every use of T in the program, a different one for every other type
/// (the static object of an inline function template exists once).
template <typename T>
const void* TypeTag() {
  static constexpr char tag = 0;
  return &tag;
}

}  // namespace gdch
