// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/suites.cpp: the implementation as the numeric backend's external operators, and the trials.
#include "proofs/conform/suites.hpp"

#include "core/external.hpp"
#include "core/lang/error.hpp"

namespace mathc::proofs::conform {
namespace {

/// An implementation seen by the numeric backend.
class as_external final : public num::external_operators {
 public:
  explicit as_external(implementation& impl) : impl_(impl) {}
  bool provides(std::string_view name) const override {
    auto const id = operator_named(name);
    return id && impl_.provides(*id);
  }
  void evaluate(std::string_view name, quat_mode mode, std::size_t n, const double* a, const double* b, double* r,
                int* status) const override {
    impl_.evaluate_arrays(*operator_named(name), mode, n, a, b, r, status);
  }

 private:
  implementation& impl_;
};

/// The external operators in force for the scope of one value, none again after it.
struct external_in_force {
  explicit external_in_force(implementation& impl) { num::use_external_operators(std::make_shared<as_external>(impl)); }
  ~external_in_force() { num::use_external_operators(nullptr); }
  external_in_force(const external_in_force&) = delete;
  external_in_force& operator=(const external_in_force&) = delete;
};

}  // namespace

std::vector<identity_under_implementation> run_suites(implementation& impl, const std::vector<suite>& suites,
                                                      std::size_t trials, std::uint64_t seed) {
  std::vector<identity_under_implementation> out;
  for (const suite& s : suites)
    for (const identity& id : s.identities) {
      identity_under_implementation r;
      r.id = &id;
      std::uint64_t const own = identity_seed(seed, id);
      try {
        r.with_reference = run_trials(id, trials, own);
        external_in_force const in_force(impl);
        r.with_implementation = run_trials(id, trials, own);
      } catch (const error& e) {
        r.error = e.message();
      }
      out.push_back(std::move(r));
    }
  return out;
}

}  // namespace mathc::proofs::conform
