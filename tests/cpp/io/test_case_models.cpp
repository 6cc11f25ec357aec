// The translation boundary (core/io/case_models.hpp) and what it makes possible: immutable
// models shared by concurrent solves, modes computed once per collective, the inflow models by
// name, and the blade inertia from the structural table.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "base/error.hpp"
#include "core/inflow/inflow_model.hpp"
#include "core/inflow/inflow_options.hpp"
#include "core/io/case_models.hpp"
#include "core/solvers/trim.hpp"
#include "tests/cpp/support/cases.hpp"

namespace rotorcraft {
namespace {

io::Case elastic_case() {
  io::Case c = testing::model_rotor(0.15);
  c.rotor.blade.lock_number = io::unset;
  c.rotor.hub.type = io::HubType::hingeless;
  c.rotor.hub.flap_hinge_over_R = 0.05;
  auto& s = c.rotor.blade.structure;
  s.r_over_R = {0.0, 1.0};
  s.mass_per_length = {0.176, 0.176};
  s.EI_flap = {200.0, 200.0};
  s.EI_lag = {2.0e4, 2.0e4};
  s.GJ = {50.0, 50.0};
  c.rotor.blade.modes.torsion = 0;
  return c;
}

TEST(CaseModels, OneProblemServesConcurrentSolvesBitwise) {
  // Two solvers on one immutable problem, on two threads, give the serial trim bit for bit:
  // all state (motion, inflow, operating point) lives in the solver.
  const io::CaseModels m = io::case_models(testing::model_rotor(0.15));
  const auto serial = solvers::solve_rotor(m.rotors.front(), m.trim, true);
  solvers::RotorSolution a, b;
  std::thread ta([&] { a = solvers::solve_rotor(m.rotors.front(), m.trim, true); });
  std::thread tb([&] { b = solvers::solve_rotor(m.rotors.front(), m.trim, true); });
  ta.join();
  tb.join();
  for (const auto* s : {&a, &b}) {
    EXPECT_EQ(s->trim.status, SolverStatus::converged);
    EXPECT_EQ(s->hub.CT, serial.hub.CT);
    EXPECT_EQ(s->collective, serial.collective);
    EXPECT_EQ(s->cyclic_sin, serial.cyclic_sin);
    EXPECT_EQ(s->beta1c, serial.beta1c);
  }
}

TEST(CaseModels, TranslationConvertsUnitsOnce) {
  io::Case c = testing::model_rotor(0.15);
  c.controls.collective_deg = 9.0;
  c.operating.shaft_angle_deg = -2.0;
  const auto m = io::case_models(c);
  const auto& p = m.rotors.front();
  const double deg = std::acos(-1.0) / 180.0;
  EXPECT_DOUBLE_EQ(p.initial.controls.theta0, 9.0 * deg);
  EXPECT_DOUBLE_EQ(p.initial.shaft_angle, -2.0 * deg);
  EXPECT_DOUBLE_EQ(p.mu, 0.15);
  EXPECT_DOUBLE_EQ(m.trim.settings.jacobian_step, c.trim.jacobian_step_deg * deg);
  EXPECT_EQ(p.inflow->name(), "uniform");
  EXPECT_FALSE(p.elastic);
}

TEST(CaseModels, ModesAreComputedOncePerCollective) {
  const auto m = io::case_models(elastic_case());
  const auto& p = m.rotors.front();
  ASSERT_TRUE(p.elastic);
  EXPECT_EQ(p.modes_at(p.modes_collective).get(), p.elastic.get());  // the cached modes
  const auto other = p.modes_at(p.modes_collective + 0.01);
  EXPECT_NE(other.get(), p.elastic.get());
  EXPECT_EQ(p.modes_at(p.modes_collective + 0.01).get(), other.get());
}

TEST(CaseModels, StructureTableAloneSetsTheBladeInertia) {
  // Uniform 0.176 kg/m from the centre (hingeless, cantilevered at 0.05 R): the rigid blade's
  // inertia from the table is the same as from mass_per_length = 0.176.
  io::Case with_mass = elastic_case();
  with_mass.rotor.blade.mass_per_length = io::RadialTable::constant(0.176);
  const io::Case alone = elastic_case();
  const auto a = io::build_rotor_model(alone), b = io::build_rotor_model(with_mass);
  EXPECT_EQ(a.flap.inertia, b.flap.inertia);
  EXPECT_EQ(a.lock_number, b.lock_number);
  // A Lock number that disagrees with the table is an input error naming the key.
  io::Case wrong = elastic_case();
  wrong.rotor.blade.lock_number = 8.0;
  try {
    io::validate(wrong);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "rotor.blade.lock_number");
    EXPECT_NE(std::string(e.what()).find("Lock number"), std::string::npos) << e.what();
  }
  // ... and one that agrees is accepted.
  io::Case right = elastic_case();
  right.rotor.blade.lock_number = a.lock_number;
  EXPECT_NO_THROW(io::validate(right));
}

TEST(InflowModels, EveryCaseChoiceIsRegisteredAndUnknownNamesAreErrors) {
  // The choices of inflow.model (the declared enum names) are exactly the registered models.
  std::vector<std::string> choices;
  for (const auto& [name, value] : enum_names(inflow::InflowModelKind{}).values)
    choices.emplace_back(name);
  EXPECT_EQ(inflow::inflow_model_names(), choices);
  const inflow::InflowSettings s;
  for (const auto& name : choices) EXPECT_EQ(inflow::make_inflow_model(name, s)->name(), name);
  try {
    inflow::make_inflow_model("dynamic", s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "inflow.model");
  }
  // The staging of the trim comes from the models themselves.
  EXPECT_TRUE(inflow::make_inflow_model("linear", s)->trim_stages().empty());
  const auto free = inflow::make_inflow_model("free_wake", s)->trim_stages();
  ASSERT_EQ(free.size(), 2u);
  EXPECT_EQ(free[0]->name(), "uniform");
  EXPECT_EQ(free[1]->name(), "prescribed_wake");
}

}  // namespace
}  // namespace rotorcraft
