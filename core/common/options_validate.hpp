#pragma once
// Validation derived from the options declarations (options.hpp): every field's own range, with
// messages "<key.path>: got <value>; <what is allowed>" (error.hpp) whose "what" is the field's
// doc. Checks that involve several keys are explicit code (core/io/case_validate.cpp), which
// uses the same message helpers declared here.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "core/common/options.hpp"
#include "core/common/radial_table.hpp"

namespace rotorcraft::options {

// Message helpers -------------------------------------------------------------------------------

// Value text for messages: "(not given)" for an unset double, else the number.
std::string text(double v);
std::string list_text(const std::vector<double>& v);
std::string index_key(const std::string& key, std::size_t i);
[[noreturn]] void fail(const std::string& key, const std::string& value,
                       const std::string& allowed);

// A double that must be given and finite.
void finite(double v, const std::string& key, const std::string& what);
void positive(double v, const std::string& key, const std::string& what);
void non_negative(double v, const std::string& key, const std::string& what);
// lo <= v < hi (closed_hi: v <= hi; open_lo: lo < v).
void in_range(double v, double lo, double hi, const std::string& key, const std::string& what,
              bool open_lo = false, bool closed_hi = false);
void int_range(int v, int lo, int hi, const std::string& key, const std::string& what);
// Counts of iterations: no upper bound (a solve can always be interrupted).
void at_least(int v, int lo, const std::string& key, const std::string& what);

enum class Sign { any, positive, non_negative };
// A radial table: a constant (r_over_R empty, one value) or r_over_R strictly increasing in
// [0, 1] with as many values; every value finite and of the required sign.
void radial_table(const RadialTable& t, const std::string& key, const std::string& what,
                  Sign sign = Sign::any, double max_value = unset);

// A number or integer checked against its Spec's range (no cross check, no "not given" test).
void check_range(double v, const std::string& key, const Spec& s);
void check_range(int v, const std::string& key, const Spec& s);

// The visitor -----------------------------------------------------------------------------------

// Checks each declared field of one struct (and its sections) on its own. Fields with a `cross`
// spec are left to the explicit checks; members of a key group may be unset (the group is
// checked explicitly too).
class FieldValidator {
 public:
  explicit FieldValidator(std::string prefix) : prefix_(std::move(prefix)) {}

  void number(const char* key, const double& x, const Spec& s) {
    if (*s.cross) return;
    const std::string k = prefix_ + key;
    if (!is_set(x)) {
      if (s.nullable || in_group(key)) return;
      fail(k, options::text(x), std::string("required: ") + s.doc);
    }
    if (!std::isfinite(x))
      fail(k, options::text(x), std::string("expected a finite number: ") + s.doc);
    check_range(x, k, s);
  }
  void integer(const char* key, const int& x, const Spec& s) {
    if (!*s.cross) check_range(x, prefix_ + key, s);
  }
  void boolean(const char*, const bool&, const Spec&) {}
  void text(const char*, const std::string&, const Spec&) {}
  template <class E>
  void choice(const char*, const E&, const Spec&) {}  // the loader accepts only declared names
  void radial_table(const char* key, const RadialTable& t, const Spec& s, Flag = no_flag()) {
    if (*s.cross) return;
    if (!t.given() && (s.nullable || in_group(key))) return;
    const Sign sign = s.min == 0 ? (s.min_open ? Sign::positive : Sign::non_negative) : Sign::any;
    options::radial_table(t, prefix_ + key, s.doc, sign, s.max == inf ? unset : s.max);
  }
  void number_list(const char*, const std::vector<double>&, const Spec&) {}
  template <class T>
  void special(const char*, const T&, const Spec&) {}
  void unavailable(const char*, const char*, const Spec&) {}
  template <class S>
  void section(const char* key, S& sub, const Spec&) {
    FieldValidator v(prefix_ + key + ".");
    visit_fields(sub, v);
  }
  template <class S>
  void section_list(const char* key, std::vector<S>& list, const Spec&) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      FieldValidator v(index_key(prefix_ + key, i) + ".");
      visit_fields(list[i], v);
    }
  }
  template <class F>
  void subsection(const char* key, const Spec&, F&& declare) {
    FieldValidator v(prefix_ + key + ".");
    declare(v);
  }
  void exactly_one_of(Keys keys) { add_group(keys); }
  void at_most_one_of(Keys keys) { add_group(keys); }

 private:
  static Flag no_flag() {
    static bool unused = false;
    return {"", unused};
  }
  void add_group(Keys keys) {
    for (const char* k : keys) grouped_.emplace_back(k);
  }
  bool in_group(const char* key) const {
    for (const auto& k : grouped_)
      if (k == key) return true;
    return false;
  }

  std::string prefix_;
  std::vector<std::string> grouped_;
};

// Checks every declared field of `o` (a section at key path `prefix`, e.g. "rotor.").
template <class T>
void validate_fields(const T& o, const std::string& prefix) {
  FieldValidator v(prefix);
  // visit_fields takes a mutable reference (one declaration serves readers and writers); the
  // validator only reads.
  visit_fields(const_cast<T&>(o), v);
}

}  // namespace rotorcraft::options
