// A naming scope that owns components: the model itself, or a subsystem inside it.
// Subsystems expose inner ports as their outer ports, so models nest
// (bench.gearbox.stage1.mesh is the component "mesh" in subsystem "stage1" in "gearbox" in model "bench").
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "lib/component.h"
#include "lib/ports.h"

namespace edrive {

class Model;
class Subsystem;

class System {
 public:
  System(Model* model, std::string prefix) : model_(model), prefix_(std::move(prefix)) {}
  virtual ~System() = default;
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  // Constructs a component T(ComponentContext, args...) named `name` inside this scope.
  template <class T, class... Args>
  T& add(const std::string& name, Args&&... args);

  // Constructs a subsystem T(System& parent, name, args...) inside this scope.
  template <class T = Subsystem, class... Args>
  T& add_subsystem(const std::string& name, Args&&... args);

  // Physical connection: same port kind only (RotaryPort with RotaryPort, ThermalPort with ThermalPort,
  // TranslationalPort with TranslationalPort).
  template <PhysicalPort P>
  void connect(const P& a, const P& b) {
    connect_physical(a, b);
  }
  void connect(const SignalOutput& out, const SignalInput& in);
  void connect(const LoadOutput& out, const LoadInput& in);
  // Connection by name (relative to this scope or full): checks the kinds at run time.
  void connect(const std::string& a, const std::string& b);

  // Full hierarchical name of a local name in this scope.
  std::string full_name(const std::string& local) const { return prefix_.empty() ? local : prefix_ + "." + local; }
  const std::string& prefix() const { return prefix_; }
  Model& model() const { return *model_; }

 protected:
  void connect_physical(const detail::PortHandle& a, const detail::PortHandle& b);
  Model* model_;
  std::string prefix_;
};

// A subsystem: a scope with outer ports (aliases of inner ports).
class Subsystem : public System {
 public:
  Subsystem(System& parent, const std::string& name);
  // Makes an inner port visible as `<subsystem>.<outer_name>` for connect-by-name.
  template <class P>
  P expose(const std::string& outer_name, const P& inner) {
    register_alias(outer_name, inner);
    return inner;
  }

 private:
  void register_alias(const std::string& outer_name, const detail::PortHandle& inner);
};

}  // namespace edrive
