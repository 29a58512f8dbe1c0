#include "components/signal/integrator.h"

#include "lib/registry.h"
#include "lib/model.h"

namespace edrive {

Integrator::Integrator(const ComponentContext& ctx, double k, double y_start, double nominal) : Element(ctx) {
  k_ = parameter("k", "1", k, Range::any(), "gain");
  u = signal_input("u", "1");
  y = signal_output("y", "1", nominal, y_start, VarKind::Differential);
}

std::string Integrator::type_name() const { return "Integrator"; }

}  // namespace edrive

EDRIVE_REGISTER_COMPONENT(Integrator, [](edrive::System& s) -> edrive::Component& { return s.add<edrive::Integrator>("integrator", 1.5); })
