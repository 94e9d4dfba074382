// SPDX-License-Identifier: GPL-2.0-or-later
// proofs/conform/plugin.cpp: a C plugin (proofs/conform/mathc_conform.h), loaded with dlopen and called in this
// process: one call at a time through mathc_<name>, or a whole batch through mathc_<name>_n where it is exported.
#include "proofs/conform/implementation.hpp"

#include "core/lang/error.hpp"

#include <dlfcn.h>

#include <array>
#include <cstdio>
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

plugin_activity* activity = nullptr;

/// A call into the plugin, recorded around it for a watcher.
class entering {
 public:
  entering(const char* name, bool batched) {
    if (!activity) return;
    std::snprintf(activity->function, sizeof activity->function, "mathc_%s%s", name, batched ? "_n" : "");
    activity->entered.fetch_add(1);
  }
  ~entering() {
    if (activity) activity->returned.fetch_add(1);
  }
  entering(const entering&) = delete;
  entering& operator=(const entering&) = delete;
};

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
      batch(calls, first, last, out);
      first = last;
    }
    return out;
  }

  void evaluate_arrays(op id, quat_mode mode, std::size_t n, const double* a, const double* b, double* r,
                       int* status) override {
    const operator_info& o = info(id);
    const entry& e = entries_[static_cast<std::size_t>(id)];
    int const m = mode_number(mode);
    if (void* f = e.batched) {
      entering const in(o.name, true);
      if (o.moded && o.arguments == 2) reinterpret_cast<binary_moded_n>(f)(n, a, b, m, r, status);
      else if (o.moded) reinterpret_cast<unary_moded_n>(f)(n, a, m, r, status);
      else if (o.arguments == 2) reinterpret_cast<binary_n>(f)(n, a, b, r, status);
      else reinterpret_cast<unary_n>(f)(n, a, r, status);
      return;
    }
    entering const in(o.name, false);
    for (std::size_t t = 0; t < n; ++t) {
      const double* x = a + t * o.width;
      const double* y = b ? b + t * o.width : nullptr;
      double* out = r + t * o.result_width;
      void* f = e.one;
      if (o.moded && o.arguments == 2) status[t] = reinterpret_cast<binary_moded>(f)(x, y, m, out);
      else if (o.moded) status[t] = reinterpret_cast<unary_moded>(f)(x, m, out);
      else if (o.arguments == 2) status[t] = reinterpret_cast<binary>(f)(x, y, out);
      else status[t] = reinterpret_cast<unary>(f)(x, out);
    }
  }

 private:
  /// Calls [first, last) of one operator and mode, through evaluate_arrays.
  void batch(const std::vector<call>& calls, std::size_t first, std::size_t last, std::vector<answer>& out) {
    const operator_info& o = info(calls[first].id);
    std::size_t const n = last - first;
    std::vector<double> x(n * o.width), y(o.arguments == 2 ? n * o.width : 0), r(n * o.result_width);
    std::vector<int> status(n, 0);
    for (std::size_t t = 0; t < n; ++t) {
      const double* in = calls[first + t].x.data();
      std::copy(in, in + o.width, x.data() + t * o.width);
      if (o.arguments == 2) std::copy(in + o.width, in + 2 * o.width, y.data() + t * o.width);
    }
    evaluate_arrays(calls[first].id, calls[first].mode, n, x.data(), o.arguments == 2 ? y.data() : nullptr, r.data(),
                    status.data());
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

void record_plugin_activity(plugin_activity* where) { activity = where; }

std::unique_ptr<implementation> load_plugin(const std::string& path) { return std::make_unique<plugin>(path); }

}  // namespace mathc::proofs::conform
