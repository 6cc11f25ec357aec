#pragma once
// The declaration vocabulary of options structs (ARCHITECTURE.md, "Shape of a physical module").
//
// Each options struct owned by a module declares its fields once, in a free function template
// found by argument-dependent lookup:
//
//   template <class V> void visit_fields(WakeOptions& o, V& v) {
//     v.number("core_radius_over_R", o.core_radius_over_R,
//              {.min = 0, .min_open = true, .doc = "tip vortex core radius / R"});
//     v.section("wake", o.wake, {.contract = true, .doc = "..."});
//   }
//
// giving the case-file key, the field, and a Spec: unit, range, nullable / required and one line
// of doc. The default is the default-constructed struct's value. Visitors derive everything else
// from this one declaration: the single-field validation (options_validate.hpp), the Python
// binding and schema (python/bindings/options_binder.hpp) and so docs/case-format.md.
//
// Visitor methods (every visitor implements all of them):
//   number(key, double&, spec)           a finite real; unset (NaN) = "not given"
//   integer(key, int&, spec)             an int
//   boolean(key, bool&, spec)            true / false
//   text(key, std::string&, spec)        a string
//   choice(key, Enum&, spec)             an enum with enum_names() (below)
//   radial_table(key, RadialTable&, spec[, Flag])   a number or a table vs r/R; the Flag names a
//                                        bool set true when a number was given (the twist)
//   number_list(key, std::vector<double>&, spec)
//   section(key, Sub&, spec)             a nested struct with its own visit_fields
//   section_list(key, std::vector<Sub>&, spec)   a list of sections, each element a Sub with its
//                                        own visit_fields (key paths rotors[1].blade.chord);
//                                        spec.unique names the element key each element gives,
//                                        once per list (the rotors' name)
//   subsection(key, spec, f)             a YAML subsection whose keys live in the same struct:
//                                        f(v) declares them (inflow.linear.f_x -> inflow.f_x)
//   special(key, T&, spec)               a kind only the case loader understands (spec.kind:
//                                        "airfoils", "trim_targets", "trim_variables");
//                                        validated explicitly
//   unavailable(key, message, spec)      a contract key that is recognised, not implemented yet
//   exactly_one_of({keys}) / at_most_one_of({keys})   key groups; declared before their keys
//
// Fields whose allowed values depend on other keys give `cross` (the allowed values in words, for
// the docs): the generic validation skips them and core/io/case_validate.cpp checks them.
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <string_view>
#include <utility>

namespace rotorcraft::options {

inline constexpr double inf = std::numeric_limits<double>::infinity();

// What a field accepts, and its doc. Designated initializers keep declarations short:
// {.unit = "m", .min = 0, .min_open = true, .doc = "rotor radius in m"}.
struct Spec {
  const char* unit = "";      // SI unit as shown in messages ("" = none)
  double min = -inf;          // range; an integer's range is closed
  double max = inf;
  bool min_open = false;      // min < value (else min <= value)
  bool max_open = false;      // value < max (else value <= max)
  bool nullable = false;      // "not given" (null / io::unset) is allowed
  bool required = false;      // the case file must give it (the loader checks)
  bool contract = false;      // a key of shared/CASE_FORMAT.md: its name never changes
  const char* doc = "";       // one line; also the "what" of validation messages
  const char* cross = "";     // allowed values checked with other keys (case_validate.cpp)
  const char* note = "";      // optional longer text for docs/case-format.md only
  const char* kind = "";      // special(): the loader's kind
  const char* future = "";    // choice(): comma-separated names recognised, not available yet
  const char* unique = "";    // section_list(): the element key every element gives, each value
                              // once per list ("name"); the loader requires it, and the explicit
                              // checks (case_validate.cpp) test that the values differ
};

// The bool a radial table sets when it was given as a number (twist: a linear twist).
struct Flag {
  const char* name;
  bool& field;
};

using Keys = std::initializer_list<const char*>;

// Enum names as spelled in case files, declared once per enum next to it:
//   constexpr auto enum_names(FarWake) {
//     return options::EnumNames<FarWake, 4>{"FarWake", {{{"auto", FarWake::automatic}, ...}}};
//   }
// type_name is the Python class (rotorcraft._core.FarWake).
template <class E, std::size_t N>
struct EnumNames {
  const char* type_name;
  std::array<std::pair<const char*, E>, N> values;
};

template <class E>
concept NamedEnum = requires(E e) { enum_names(e); };

template <NamedEnum E>
const char* name_of(E e) {
  for (const auto& [name, value] : enum_names(E{}).values)
    if (value == e) return name;
  return "unknown";
}

// The enum value of a case-file name; false when there is none.
template <NamedEnum E>
bool parse(std::string_view name, E& out) {
  for (const auto& [n, value] : enum_names(E{}).values) {
    if (name == n) {
      out = value;
      return true;
    }
  }
  return false;
}

}  // namespace rotorcraft::options
