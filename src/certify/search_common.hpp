// SPDX-License-Identifier: GPL-3.0-or-later
// What the uniform and the adaptive certifying searches share (internal header of src/certify/):
// why a search stopped, the wall-clock and progress polling of SearchOptions, and the
// open-addressing hash map (linear probing, key and value in one slot: one cache miss per
// lookup) of their cell tables, which are looked up tens of millions of times per decision;
// std::unordered_map's node allocation dominated their profiles.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "cagekit/certify/escape_search.hpp"

namespace cagekit::certify::detail {

enum class Stop { none, budget, time, cancelled, resolution };

inline const char* stop_reason(Stop s) {
  switch (s) {
    case Stop::time: return "time limit";
    case Stop::cancelled: return "cancelled";
    case Stop::budget: return "cell budget exhausted";
    case Stop::resolution: return "resolution limit (cell indices)";
    case Stop::none: break;
  }
  return "undecided at the finest level tried (max_levels)";
}

/// Stop::time past SearchOptions::time_limit_seconds (0: none), Stop::cancelled when the
/// progress hook asks to stop, otherwise Stop::none.
inline Stop poll_limits(const SearchOptions& opt, std::chrono::steady_clock::time_point t0, int level,
                        std::size_t cells) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (opt.time_limit_seconds > 0 && s > opt.time_limit_seconds) return Stop::time;
  if (opt.progress && !opt.progress(SearchProgress{level, cells, s})) return Stop::cancelled;
  return Stop::none;
}

/// Finalizer of splitmix64: spreads packed cell indices over the table.
inline std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 31;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 29;
  return x;
}

/// Key must be equality-comparable; `empty` is a key value that never occurs (the callers'
/// packed indices are bounded so that the all-ones pattern is free). Hash maps a key to 64 bits.
template <class Key, class Value, class Hash>
class FlatMap {
 public:
  explicit FlatMap(Key empty) : empty_(empty) { rehash(std::size_t{1} << 12); }

  Value* find(const Key& key) {
    for (std::size_t h = Hash{}(key) & mask_; !(slots_[h].key == empty_); h = (h + 1) & mask_)
      if (slots_[h].key == key) return &slots_[h].val;
    return nullptr;
  }
  const Value* find(const Key& key) const { return const_cast<FlatMap*>(this)->find(key); }

  /// The value stored under `key`, inserting `v` first when the key is absent.
  Value& emplace(const Key& key, const Value& v) {
    if ((size_ + 1) * 10 > slots_.size() * 7) rehash(slots_.size() * 2);
    std::size_t h = Hash{}(key) & mask_;
    while (!(slots_[h].key == empty_) && !(slots_[h].key == key)) h = (h + 1) & mask_;
    if (slots_[h].key == empty_) {
      slots_[h].key = key;
      slots_[h].val = v;
      ++size_;
    }
    return slots_[h].val;
  }
  std::size_t size() const { return size_; }

 private:
  struct Slot {
    Key key;
    Value val;
  };
  void rehash(std::size_t cap) {
    std::vector<Slot> old = std::move(slots_);
    slots_.assign(cap, Slot{empty_, Value{}});
    mask_ = cap - 1;
    size_ = 0;
    for (const Slot& s : old)
      if (!(s.key == empty_)) emplace(s.key, s.val);
  }
  Key empty_;
  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
};

}  // namespace cagekit::certify::detail
