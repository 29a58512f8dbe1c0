#include "models/vehicle/energy_meters.h"

#include "lib/model.h"

namespace edrive::vehicle {

SignSplitIntegrator::SignSplitIntegrator(const ComponentContext& ctx, double nominal) : Element(ctx) {
  u = signal_input("u", "1");
  pos = signal_output("pos", "1", nominal, 0.0, VarKind::Differential);
  neg = signal_output("neg", "1", nominal, 0.0, VarKind::Differential);
}

std::string SignSplitIntegrator::type_name() const { return "SignSplitIntegrator"; }

ProductIntegrator::ProductIntegrator(const ComponentContext& ctx, double nominal) : Element(ctx) {
  u1 = signal_input("u1", "1");
  u2 = signal_input("u2", "1");
  y = signal_output("y", "1", nominal, 0.0, VarKind::Differential);
}

std::string ProductIntegrator::type_name() const { return "ProductIntegrator"; }

KineticWorkMeter::KineticWorkMeter(const ComponentContext& ctx, Motion motion, double inertia, double nominal)
    : Element(ctx), motion_(motion) {
  if (motion == Motion::Rotary) {
    flange = rotary_port("flange");
    J_ = parameter("J", "kg.m2", inertia, Range::non_negative(), "inertia of the metered body (copied from it)");
  } else {
    road = translational_port("road");
    J_ = parameter("m", "kg", inertia, Range::non_negative(), "mass of the metered body (copied from it)");
  }
  E = signal_output("E", "J", nominal, 0.0, VarKind::Differential);
}

std::string KineticWorkMeter::type_name() const { return "KineticWorkMeter"; }

}  // namespace edrive::vehicle
