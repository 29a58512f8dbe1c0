// The implicit sink of an unconnected optional heat port is eliminated at assembly (lib/model.cpp
// eliminate_implicit_heat_sinks): no unknowns, the heat and the temperature still available by name, the
// temperature a parameter, and a clear error where the port's unknown is asked for.
#include <gtest/gtest.h>

#include "components/rotary/damper.h"
#include "components/rotary/fixed.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "lib/error.h"
#include "solver/steady_state_solver.h"
#include "tests/test_support.h"

namespace edrive {
namespace {

// T = 10 N m through a damper d = 2 N m s/rad to the housing: w = T / d = 5 rad/s, heat T w = 50 W.
struct DampedShaft {
  DampedShaft() : m("s") {
    auto& T = m.add<Constant>("T", 10.0, "N.m");
    auto& src = m.add<TorqueSource>("src");
    auto& d = m.add<Damper>("d", 2.0);
    auto& housing = m.add<Fixed>("housing");
    m.connect(T.y, src.tau);
    m.connect(src.flange, d.flange_a);
    m.connect(d.flange_b, housing.flange);
    m.assemble();
  }
  Model m;
};

TEST(EliminatedSinks, HeatAndTemperatureByNameWithoutUnknowns) {
  DampedShaft s;
  for (const auto& u : s.m.unknowns()) EXPECT_EQ(u.name.find("_sink"), std::string::npos) << u.name;
  ASSERT_EQ(s.m.eliminated().size(), 2u);
  const auto y = SteadyStateSolver(s.m).solve(0.0).y;
  EXPECT_NEAR(s.m.value_of("s.d.heat_port_sink.Q_flow", y.data()), 50.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.m.value_of("s.d.heat_port_sink.port.T", y.data()), s.m.parameters().value("s.d.heat_port_sink.T"));
  // The sink temperature is a parameter: setting it moves the reported temperature.
  s.m.parameters().set("s.d.heat_port_sink.T", 350.0);
  EXPECT_DOUBLE_EQ(s.m.value_of("s.d.heat_port_sink.port.T", y.data()), 350.0);
}

TEST(EliminatedSinks, AskingForThePortsUnknownNamesTheSinkParameter) {
  DampedShaft s;
  test::expect_error<ModelError>([&] { s.m.across("s.d.heat_port.T"); },
                                 {"s.d.heat_port.T", "unconnected optional heat port", "s.d.heat_port_sink.T"});
  test::expect_error<ModelError>([&] { s.m.value_of("s.d.no_such", nullptr); }, {"s.d.no_such"});
}

}  // namespace
}  // namespace edrive
