#include "contact_table.hpp"

namespace polydem {

void ContactTable::update(const PairList& pairs) {
  spare_.clear();
  spare_.reserve(pairs.size());
  std::size_t old = 0;
  for (const Pair& p : pairs) {
    while (old < records_.size() && Pair{records_[old].i, records_[old].j} < p) ++old;
    if (old < records_.size() && records_[old].i == p.i && records_[old].j == p.j) {
      spare_.push_back(records_[old++]);
    } else {
      Contact c;
      c.i = p.i;
      c.j = p.j;
      spare_.push_back(c);
    }
  }
  records_.swap(spare_);
}

void ContactTable::remap(const std::vector<std::uint32_t>& old_to_new) {
  std::size_t out = 0;
  for (const Contact& c : records_) {
    const std::uint32_t i = old_to_new[c.i], j = old_to_new[c.j];
    if (i == ~0u || j == ~0u) continue;
    records_[out] = c;
    records_[out].i = i;
    records_[out].j = j;
    ++out;
  }
  records_.resize(out);
}

void ContactTable::index_bodies(std::size_t body_count) {
  offsets_.assign(body_count + 1, 0);
  for (const Contact& c : records_) {
    ++offsets_[c.i + 1];
    ++offsets_[c.j + 1];
  }
  for (std::size_t b = 0; b < body_count; ++b) offsets_[b + 1] += offsets_[b];
  by_body_.resize(offsets_[body_count]);
  // Filling in record order keeps each body's list in canonical order.
  std::vector<std::uint32_t>& fill = fill_;
  fill.assign(offsets_.begin(), offsets_.end() - 1);
  for (std::uint32_t k = 0; k < records_.size(); ++k) {
    by_body_[fill[records_[k].i]++] = {k, -1};
    by_body_[fill[records_[k].j]++] = {k, +1};
  }
}

}  // namespace polydem
