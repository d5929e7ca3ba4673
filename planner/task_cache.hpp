// One task's memo of MAXQ-OP evaluations: abstract key → (value, first primitive action,
// the depth d[i] it was computed at). Dense (a table indexed by the key) when the domain
// bounds its keys, else open addressing with linear probing; no allocation except when
// the hashed table grows.
#pragma once
#include <climits>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/domain.hpp"

namespace planner {

/// One memo entry: the value, the first primitive action and the depth d[i] it was
/// computed at (kEmpty: no entry; never ≤ a real depth, so it is never reused and always
/// replaced).
struct CacheEntry {
  static constexpr int kEmpty = INT_MAX;
  double value = 0.0;
  Action action = -1;
  int depth = kEmpty;
};

class TaskCache {
 public:
  using Entry = CacheEntry;
  static constexpr int kEmpty = CacheEntry::kEmpty;
  static constexpr CacheEntry kNone{};

  /// A dense table for keys 0 .. bound-1.
  void make_dense(std::uint64_t bound) {
    dense_ = true;
    table_.assign(bound, Entry{});
    dense_size_ = bound;
    keys_.clear();
  }
  bool dense() const { return dense_; }
  /// Keys a dense table holds (0 for a hashed one).
  std::uint64_t dense_bound() const { return dense_ ? dense_size_ : 0; }
  /// A hash table that grows as it fills. It allocates at its first entry, so that an
  /// unused table (most of a large hierarchy's, in one decision) costs nothing to make or
  /// to clear.
  void make_hashed() {
    dense_ = false;
    dense_size_ = 0;
    table_.clear();
    keys_.clear();
    used_ = 0;
  }
  /// Forget every entry, keeping the shape.
  void clear() {
    if (dense_) {
      for (auto& e : table_) e = Entry{};
    } else {
      make_hashed();
    }
  }

  /// The entry of `key`, or an empty one (depth kEmpty).
  const Entry& find(std::uint64_t key) const {
    if (dense_) return key < dense_size_ ? table_[key] : kNone;
    if (table_.empty()) return kNone;
    const std::size_t mask = table_.size() - 1;
    for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask) {
      if (table_[i].depth == kEmpty) return table_[i];
      if (keys_[i] == key) return table_[i];
    }
  }

  /// Stores (value, action) computed at `depth` unless the entry already holds a result
  /// computed with more remaining budget (a smaller depth): replace iff depth ≤ stored.
  void offer(std::uint64_t key, int depth, double value, Action action) {
    Entry* e;
    if (dense_) {
      check_dense(key);
      e = &table_[key];
    } else {
      e = &slot(key);
    }
    if (depth <= e->depth) *e = Entry{value, action, depth};
  }

  std::size_t size() const {
    std::size_t n = 0;
    for (const auto& e : table_) n += e.depth != kEmpty;
    return n;
  }

 private:
  // Small at first: a large hierarchy stores a few entries in many tasks per decision.
  static constexpr std::size_t kInitialCapacity = 16;

  static std::size_t mix(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdull;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  void check_dense(std::uint64_t key) const {
    if (key >= dense_size_)
      throw std::out_of_range("task cache: abstract key " + std::to_string(key) + " not below the domain's bound " +
                              std::to_string(dense_size_));
  }
  // The slot of key in the hashed table, claimed when new (a claimed slot always gets a
  // real depth at once: offer writes every new entry).
  Entry& slot(std::uint64_t key) {
    if (table_.empty()) {
      table_.assign(kInitialCapacity, Entry{});
      keys_.assign(kInitialCapacity, 0);
    }
    if (2 * (used_ + 1) > table_.size()) grow();
    const std::size_t mask = table_.size() - 1;
    for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask) {
      if (table_[i].depth == kEmpty) {
        keys_[i] = key;
        ++used_;
        return table_[i];
      }
      if (keys_[i] == key) return table_[i];
    }
  }
  void grow() {
    std::vector<Entry> old_table = std::move(table_);
    std::vector<std::uint64_t> old_keys = std::move(keys_);
    table_.assign(old_table.size() * 2, Entry{});
    keys_.assign(table_.size(), 0);
    used_ = 0;
    for (std::size_t i = 0; i < old_table.size(); ++i)
      if (old_table[i].depth != kEmpty) slot(old_keys[i]) = old_table[i];
  }

  bool dense_ = true;
  std::uint64_t dense_size_ = 0;
  std::vector<Entry> table_;
  std::vector<std::uint64_t> keys_;
  std::size_t used_ = 0;
};

}  // namespace planner
