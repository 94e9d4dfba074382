// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/storage.cpp: block-wise rotations of four components.
#include "proofs/conform/storage.hpp"

#include <algorithm>

namespace mathc::proofs::conform {
namespace {

/// Each block of four of the first `n` doubles rotated: the scalar moved from first to last, or back.
void rotate_blocks(double* x, int n, bool scalar_to_last) {
  for (int b = 0; b + 4 <= n; b += 4) {
    if (scalar_to_last) std::rotate(x + b, x + b + 1, x + b + 4);
    else std::rotate(x + b, x + b + 3, x + b + 4);
  }
}

class reordering final : public implementation {
 public:
  reordering(std::unique_ptr<implementation> impl, storage s) : impl_(std::move(impl)), storage_(s) {}
  std::string name() const override { return impl_->name(); }
  bool provides(op id) const override { return impl_->provides(id); }
  std::vector<answer> evaluate(const std::vector<call>& calls) override {
    std::vector<call> in;
    in.reserve(calls.size());
    for (const call& c : calls) in.push_back(stored(c, storage_));
    std::vector<answer> out = impl_->evaluate(in);
    for (std::size_t t = 0; t < out.size(); ++t) out[t] = read_back(out[t], calls[t].id, storage_);
    return out;
  }

 private:
  std::unique_ptr<implementation> impl_;
  storage storage_;
};

}  // namespace

const char* to_string(storage s) { return s == storage::scalar_first ? "w x y z" : "x y z w"; }

std::optional<storage> parse_storage(std::string_view name) {
  if (name == "wxyz") return storage::scalar_first;
  if (name == "xyzw") return storage::scalar_last;
  return std::nullopt;
}

call stored(const call& c, storage s) {
  call out = c;
  if (s == storage::scalar_last) rotate_blocks(out.x.data(), info(c.id).arguments * info(c.id).width, true);
  return out;
}

call read_back(const call& c, storage s) {
  call out = c;
  if (s == storage::scalar_last) rotate_blocks(out.x.data(), info(c.id).arguments * info(c.id).width, false);
  return out;
}

answer read_back(const answer& a, op id, storage s) {
  answer out = a;
  if (s == storage::scalar_last && a.defined) rotate_blocks(out.value.data(), info(id).result_width, false);
  return out;
}

answer stored(const answer& a, op id, storage s) {
  answer out = a;
  if (s == storage::scalar_last && a.defined) rotate_blocks(out.value.data(), info(id).result_width, true);
  return out;
}

std::unique_ptr<implementation> reordered(std::unique_ptr<implementation> impl, storage s) {
  if (s == storage::scalar_first) return impl;
  return std::make_unique<reordering>(std::move(impl), s);
}

}  // namespace mathc::proofs::conform
