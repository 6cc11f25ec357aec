#include "core/common/options_validate.hpp"

#include <sstream>

namespace rotorcraft::options {

std::string text(double v) { return is_set(v) ? to_text(v) : std::string("(not given)"); }

std::string list_text(const std::vector<double>& v) {
  std::ostringstream s;
  s << '[';
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << text(v[i]);
  s << ']';
  return s.str();
}

std::string index_key(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

void fail(const std::string& key, const std::string& value, const std::string& allowed) {
  throw InputError(key, value, allowed);
}

void finite(double v, const std::string& key, const std::string& what) {
  if (!is_set(v)) fail(key, text(v), "required: " + what);
  if (!std::isfinite(v)) fail(key, text(v), "expected a finite number: " + what);
}

void positive(double v, const std::string& key, const std::string& what) {
  finite(v, key, what);
  if (!(v > 0)) fail(key, text(v), "expected a number > 0: " + what);
}

void non_negative(double v, const std::string& key, const std::string& what) {
  finite(v, key, what);
  if (!(v >= 0)) fail(key, text(v), "expected a number >= 0: " + what);
}

void in_range(double v, double lo, double hi, const std::string& key, const std::string& what,
              bool open_lo, bool closed_hi) {
  finite(v, key, what);
  const bool ok_lo = open_lo ? v > lo : v >= lo;
  const bool ok_hi = closed_hi ? v <= hi : v < hi;
  if (!(ok_lo && ok_hi)) {
    std::ostringstream s;
    s << "expected " << to_text(lo) << (open_lo ? " < " : " <= ") << "value"
      << (closed_hi ? " <= " : " < ") << to_text(hi) << ": " << what;
    fail(key, text(v), s.str());
  }
}

void int_range(int v, int lo, int hi, const std::string& key, const std::string& what) {
  if (v < lo || v > hi) {
    fail(key, std::to_string(v),
         "expected an integer " + std::to_string(lo) + " <= value <= " + std::to_string(hi) + ": " +
             what);
  }
}

void at_least(int v, int lo, const std::string& key, const std::string& what) {
  if (v < lo) {
    fail(key, std::to_string(v), "expected an integer >= " + std::to_string(lo) + ": " + what);
  }
}

void radial_table(const RadialTable& t, const std::string& key, const std::string& what,
                  Sign sign, double max_value) {
  if (!t.given()) {
    fail(key, "(not given)", "required: " + what + ", a number or {r_over_R: [...], value: [...]}");
  }
  if (t.r_over_R.empty()) {
    if (t.value.size() != 1) {
      fail(key + ".value", list_text(t.value),
           "a constant has exactly one value (give r_over_R for a table)");
    }
  } else {
    if (t.value.size() != t.r_over_R.size()) {
      fail(key + ".value", list_text(t.value),
           "expected as many values as r_over_R entries (" + std::to_string(t.r_over_R.size()) +
               ")");
    }
    for (std::size_t i = 0; i < t.r_over_R.size(); ++i) {
      const double r = t.r_over_R[i];
      const std::string k = index_key(key + ".r_over_R", i);
      in_range(r, 0.0, 1.0, k, "r/R of a table entry", false, true);
      if (i > 0 && !(r > t.r_over_R[i - 1])) {
        fail(key + ".r_over_R", list_text(t.r_over_R), "expected strictly increasing r/R values");
      }
    }
  }
  for (std::size_t i = 0; i < t.value.size(); ++i) {
    const double v = t.value[i];
    const std::string k = t.r_over_R.empty() ? key : index_key(key + ".value", i);
    switch (sign) {
      case Sign::any:
        finite(v, k, what);
        break;
      case Sign::positive:
        positive(v, k, what);
        break;
      case Sign::non_negative:
        non_negative(v, k, what);
        break;
    }
    if (is_set(max_value) && v > max_value) {
      fail(k, text(v), "expected a value <= " + to_text(max_value) + ": " + what);
    }
  }
}

// The message forms of the explicit helpers above, chosen from the declared range: both ends
// (in_range), a lower end of 0 (positive, non_negative) or any other one end.
void check_range(double v, const std::string& key, const Spec& s) {
  const bool has_min = s.min != -inf, has_max = s.max != inf;
  if (has_min && has_max) {
    in_range(v, s.min, s.max, key, s.doc, s.min_open, !s.max_open);
  } else if (has_min) {
    if (s.min_open ? v > s.min : v >= s.min) return;
    fail(key, text(v),
         std::string("expected a number ") + (s.min_open ? "> " : ">= ") + to_text(s.min) + ": " +
             s.doc);
  } else if (has_max) {
    if (s.max_open ? v < s.max : v <= s.max) return;
    fail(key, text(v),
         std::string("expected a number ") + (s.max_open ? "< " : "<= ") + to_text(s.max) + ": " +
             s.doc);
  }
}

void check_range(int v, const std::string& key, const Spec& s) {
  const bool has_min = s.min != -inf, has_max = s.max != inf;
  if (has_min && has_max) {
    int_range(v, static_cast<int>(s.min), static_cast<int>(s.max), key, s.doc);
  } else if (has_min) {
    at_least(v, static_cast<int>(s.min), key, s.doc);
  } else if (has_max && v > s.max) {
    fail(key, std::to_string(v),
         "expected an integer <= " + std::to_string(static_cast<int>(s.max)) + ": " + s.doc);
  }
}

}  // namespace rotorcraft::options
