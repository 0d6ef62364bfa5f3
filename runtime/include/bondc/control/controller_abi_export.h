#pragma once
/// @file
/// BONDC_EXPORT_CONTROLLER(Controller, Descriptor): defines the entry point
/// `bondc_controller_entry()` of bondc/control/controller_abi.h for a
/// generated controller class. `Descriptor` says what the class does not:
///
///     static constexpr const char* kClass;              // the class's name
///     static constexpr const auto& kJointNames = ...;   // its robot code's
///     static constexpr const auto& kLowerLimits = ...;  // std::arrays
///     static constexpr const auto& kUpperLimits = ...;
///     static constexpr std::array<const char*, N> kParams;
///     static void write(Controller::Params&, const double* values);
///     static void read(const Controller::Params&, double* values);
///
/// with write() and read() in the order of kParams. The runner generates it
/// from the model (codegen/controller_abi_wrapper.h). One such macro per
/// shared object: the symbol is unmangled. BONDC_REGISTER_CONTROLLER
/// instead defines a registry entry, any number per program.

#include <array>
#include <cstddef>
#include <new>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "bondc/control/controller_abi.h"

namespace bondc::control::abi_detail {

/// The Telemetry's field names, from its for_each(), built once (the views'
/// data are the generated string literals, hence NUL-terminated).
template <class Controller>
const std::vector<const char*>& telemetry_names() {
  static const std::vector<const char*> names = [] {
    std::vector<const char*> out;
    typename Controller::Telemetry{}.for_each([&](std::string_view name, double) { out.push_back(name.data()); });
    return out;
  }();
  return names;
}

template <class Controller, class Descriptor>
struct Exporter {
  using Vector = typename Controller::Vector;
  static constexpr int n = Controller::kDof;

  static void* create(const double* params) {
    typename Controller::Params p;
    Descriptor::write(p, params);
    return new (std::nothrow) Controller(p);
  }
  static void destroy(void* c) { delete static_cast<Controller*>(c); }
  static void step(void* self, double t, const double* q, const double* qd, double* tau, double* telemetry) {
    const Eigen::Map<const Vector> qm(q), qdm(qd);
    Vector out;
    if (telemetry == nullptr) {
      static_cast<Controller*>(self)->step(t, qm, qdm, out, nullptr);
    } else {
      typename Controller::Telemetry tm{};
      static_cast<Controller*>(self)->step(t, qm, qdm, out, &tm);
      std::size_t k = 0;
      tm.for_each([&](std::string_view, double v) { telemetry[k++] = v; });
    }
    Eigen::Map<Vector> tau_out(tau);
    tau_out = out;
  }

  static const bondc_controller_abi* table() {
    static const std::array<const char*, n> joints = [] {
      std::array<const char*, n> out{};
      for (int i = 0; i < n; ++i) out[std::size_t(i)] = Descriptor::kJointNames[std::size_t(i)].data();
      return out;
    }();
    static const std::array<double, Descriptor::kParams.size()> defaults = [] {
      std::array<double, Descriptor::kParams.size()> out{};
      Descriptor::read(typename Controller::Params{}, out.data());
      return out;
    }();
    static const bondc_controller_abi abi = {
        BONDC_CONTROLLER_ABI_VERSION,
        Descriptor::kClass,
        Controller::kRobotName.data(),
        n,
        joints.data(),
        Controller::kQ0.data(),
        Controller::kTorqueLimits.data(),
        Descriptor::kLowerLimits.data(),
        Descriptor::kUpperLimits.data(),
        static_cast<int>(Descriptor::kParams.size()),
        Descriptor::kParams.data(),
        defaults.data(),
        static_cast<int>(telemetry_names<Controller>().size()),
        telemetry_names<Controller>().data(),
        &create,
        &destroy,
        &step,
    };
    return &abi;
  }
};

}  // namespace bondc::control::abi_detail

namespace bondc::control {

/// A controller linked into a program (a registry of them: `bondc
/// experiment`'s in-tree controllers), found by the name of its model and
/// valid for a model only while the code generated from it now is the code
/// compiled in: `code_hash` identifies that code (driver/model_cache.h's
/// code_hash() of the files `bondc generate SOURCE_LABEL [--top TOP]`
/// writes). A built-in controller, written by hand, has no source label.
struct RegisteredController {
  const char* model;         ///< the model's name, or the built-in's
  const char* source_label;  ///< the .bg as `bondc generate` named it; "" for a built-in
  const char* top;           ///< its --top, or ""
  const char* code_hash;     ///< "" for a built-in
  const bondc_controller_abi* (*entry)();
};

}  // namespace bondc::control

#define BONDC_EXPORT_CONTROLLER(Controller, Descriptor)                                            \
  extern "C" __attribute__((visibility("default"))) const bondc_controller_abi* bondc_controller_entry() { \
    return ::bondc::control::abi_detail::Exporter<Controller, Descriptor>::table();                   \
  }

/// Defines `const bondc::control::RegisteredController Variable` for
/// `Controller` (a registry entry instead of the shared object's symbol).
#define BONDC_REGISTER_CONTROLLER(Variable, Controller, Descriptor, Model, SourceLabel, Top, CodeHash) \
  extern const ::bondc::control::RegisteredController Variable;                                     \
  const ::bondc::control::RegisteredController Variable = {                                         \
      Model, SourceLabel, Top, CodeHash, &::bondc::control::abi_detail::Exporter<Controller, Descriptor>::table}
