// The options vocabulary (core/common/options.hpp): enum names as spelled in case files, and the
// single-field validation derived from a declaration (options_validate.hpp), whose messages read
// "key: got value; allowed" with the declared doc as the "what".
#include <gtest/gtest.h>

#include <string>

#include "core/common/options_validate.hpp"
#include "core/io/case_input.hpp"

namespace rotorcraft {
namespace {

std::string message_of(const io::Case& c) {
  try {
    io::validate(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Options, EnumNamesAreTheCaseFileSpellings) {
  EXPECT_STREQ(io::to_string(io::FarWake::automatic), "auto");
  io::FarWake w = io::FarWake::none;
  EXPECT_TRUE(options::parse("auto", w));
  EXPECT_EQ(w, io::FarWake::automatic);
  EXPECT_FALSE(options::parse("automatic", w));
  EXPECT_STREQ(io::to_string(io::TrimTarget::CT_over_sigma), "CT_over_sigma");
}

TEST(Options, DeclaredRangesGiveTheMessages) {
  io::Case c;  // defaults: only the required keys need giving for the first error
  c.rotor.radius = 1.0;
  c.rotor.tip_speed = 200.0;
  c.rotor.blade.chord = RadialTable::constant(0.05);
  c.rotor.blade.lock_number = 6.0;
  c.rotor.blade.section_model = io::SectionModel::linear;
  EXPECT_EQ(message_of(c), "");
  io::Case bad = c;
  bad.inflow.wake.core_radius_over_R = 0.0;
  EXPECT_EQ(message_of(bad),
            "inflow.wake.core_radius_over_R: got 0; expected a number > 0: tip vortex core "
            "radius / R");
  bad = c;
  bad.rotor.hub.flap_hinge_over_R = 0.5;
  EXPECT_EQ(message_of(bad),
            "rotor.hub.flap_hinge_over_R: got 0.5; expected 0 <= value < 0.5: flap hinge offset "
            "as a fraction of the radius");
  bad = c;
  bad.rotor.blades = 65;
  EXPECT_EQ(message_of(bad),
            "rotor.blades: got 65; expected an integer 1 <= value <= 64: number of blades");
  bad = c;
  bad.trim.max_iterations = 0;
  EXPECT_EQ(message_of(bad), "trim.max_iterations: got 0; expected an integer >= 1: trim iterations");
  bad = c;
  bad.rotor.radius = io::unset;
  EXPECT_EQ(message_of(bad), "rotor.radius: got (not given); required: rotor radius in m");
  bad = c;
  bad.inflow.f_x = options::inf;  // a subsection key: inflow.linear.f_x
  EXPECT_EQ(message_of(bad),
            "inflow.linear.f_x: got inf; expected a finite number: linear inflow longitudinal "
            "factor");
  bad = c;
  bad.rotor.blade.tip_relief = RadialTable::constant(1.5);
  EXPECT_EQ(message_of(bad),
            "rotor.blade.tip_relief: got 1.5; expected a value <= 1: tip-relief factor f_M = "
            "M_eff / M, 0 < f_M <= 1");
}

TEST(Options, GroupMembersAndNullableKeysMayBeUnset) {
  io::Case c;
  c.rotor.radius = 1.0;
  c.rotor.rpm = 1000.0;  // tip_speed and omega unset: the group is checked explicitly
  c.rotor.blade.chord = RadialTable::constant(0.05);
  c.rotor.blade.mass_per_length = RadialTable::constant(1.0);  // lock_number unset
  c.rotor.blade.section_model = io::SectionModel::linear;
  EXPECT_EQ(message_of(c), "");
  c.rotor.omega = 100.0;
  EXPECT_EQ(message_of(c).rfind("rotor.tip_speed: got rpm = 1000, omega = 100; give exactly one",
                                0),
            0u);
}

}  // namespace
}  // namespace rotorcraft
