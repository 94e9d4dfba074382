// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/plugin.cpp: a C plugin (proofs/conform/mathc_conform.h), loaded with dlopen and called in this
// process: one call at a time through mathc_<name>, or a whole batch through mathc_<name>_n where it is exported.
#include "proofs/conform/implementation.hpp"

#include "core/lang/error.hpp"

#include <dlfcn.h>

#include <array>
#include <filesystem>

namespace mathc::proofs::conform {
namespace {

using unary = int (*)(const double*, double*);
using binary = int (*)(const double*, const double*, double*);
using unary_moded = int (*)(const double*, int, double*);
using binary_moded = int (*)(const double*, const double*, int, double*);
using unary_n = void (*)(std::size_t, const double*, double*, int*);
using binary_n = void (*)(std::size_t, const double*, const double*, double*, int*);
using unary_moded_n = void (*)(std::size_t, const double*, int, double*, int*);
using binary_moded_n = void (*)(std::size_t, const double*, const double*, int, double*, int*);

struct entry {
  void* one = nullptr;      ///< mathc_<name>
  void* batched = nullptr;  ///< mathc_<name>_n
};

int mode_number(quat_mode m) { return m == quat_mode::dual ? 1 : 0; }

class plugin final : public implementation {
 public:
  explicit plugin(const std::string& path) : path_(path) {
    // A bare name is a file here, as the user means it, not a library for the loader to look up.
    std::string const file = path.find('/') == std::string::npos ? "./" + path : path;
    handle_ = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) {
      const char* why = ::dlerror();
      throw error("cannot load the plugin " + path + ": " + (why ? why : "dlopen failed"), error_kind::file);
    }
    bool any = false;
    for (const auto& o : operators()) {
      std::string const symbol = std::string("mathc_") + o.name;
      entry& e = entries_[static_cast<std::size_t>(o.id)];
      e.one = ::dlsym(handle_, symbol.c_str());
      e.batched = ::dlsym(handle_, (symbol + "_n").c_str());
      any = any || e.one || e.batched;
    }
    if (!any) {
      ::dlclose(handle_);
      throw error("the plugin " + path + " exports none of the mathc_* functions of mathc_conform.h", error_kind::file);
    }
  }
  ~plugin() override { ::dlclose(handle_); }
  plugin(const plugin&) = delete;
  plugin& operator=(const plugin&) = delete;

  std::string name() const override { return path_; }
  bool provides(op id) const override {
    const entry& e = entries_[static_cast<std::size_t>(id)];
    return e.one || e.batched;
  }

  std::vector<answer> evaluate(const std::vector<call>& calls) override {
    std::vector<answer> out(calls.size());
    // Runs of one operator and mode go to the batched form in one call.
    for (std::size_t first = 0; first < calls.size();) {
      std::size_t last = first + 1;
      while (last < calls.size() && calls[last].id == calls[first].id && calls[last].mode == calls[first].mode) ++last;
      const entry& e = entries_[static_cast<std::size_t>(calls[first].id)];
      if (e.batched) batch(e.batched, calls, first, last, out);
      else
        for (std::size_t t = first; t < last; ++t) out[t] = one(e.one, calls[t]);
      first = last;
    }
    return out;
  }

 private:
  static answer one(void* f, const call& c) {
    const operator_info& o = info(c.id);
    answer a;
    const double* x = c.x.data();
    const double* y = x + o.width;
    int status = 0;
    if (o.moded && o.arguments == 2) status = reinterpret_cast<binary_moded>(f)(x, y, mode_number(c.mode), a.value.data());
    else if (o.moded) status = reinterpret_cast<unary_moded>(f)(x, mode_number(c.mode), a.value.data());
    else if (o.arguments == 2) status = reinterpret_cast<binary>(f)(x, y, a.value.data());
    else status = reinterpret_cast<unary>(f)(x, a.value.data());
    a.defined = status == 0;
    if (!a.defined) a.reason = "returned " + std::to_string(status);
    return a;
  }

  static void batch(void* f, const std::vector<call>& calls, std::size_t first, std::size_t last,
                    std::vector<answer>& out) {
    const operator_info& o = info(calls[first].id);
    std::size_t const n = last - first;
    std::vector<double> x(n * o.width), y(o.arguments == 2 ? n * o.width : 0), r(n * o.result_width);
    std::vector<int> status(n, 0);
    for (std::size_t t = 0; t < n; ++t) {
      const double* in = calls[first + t].x.data();
      std::copy(in, in + o.width, x.data() + t * o.width);
      if (o.arguments == 2) std::copy(in + o.width, in + 2 * o.width, y.data() + t * o.width);
    }
    int const mode = mode_number(calls[first].mode);
    if (o.moded && o.arguments == 2) reinterpret_cast<binary_moded_n>(f)(n, x.data(), y.data(), mode, r.data(), status.data());
    else if (o.moded) reinterpret_cast<unary_moded_n>(f)(n, x.data(), mode, r.data(), status.data());
    else if (o.arguments == 2) reinterpret_cast<binary_n>(f)(n, x.data(), y.data(), r.data(), status.data());
    else reinterpret_cast<unary_n>(f)(n, x.data(), r.data(), status.data());
    for (std::size_t t = 0; t < n; ++t) {
      answer& a = out[first + t];
      a.defined = status[t] == 0;
      if (!a.defined) a.reason = "returned " + std::to_string(status[t]);
      else std::copy(r.data() + t * o.result_width, r.data() + (t + 1) * o.result_width, a.value.data());
    }
  }

  std::string path_;
  void* handle_ = nullptr;
  std::array<entry, 12> entries_{};
};

}  // namespace

std::unique_ptr<implementation> load_plugin(const std::string& path) { return std::make_unique<plugin>(path); }

}  // namespace mathc::proofs::conform
