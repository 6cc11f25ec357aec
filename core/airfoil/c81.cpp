// C81 airfoil table files (see docs/airfoil-tables.md for the layout).
//
// Reader: every data line is first read as fixed 7-column fields (the standard layout, where
// fields may touch, e.g. "-180.00-0.0012"); if that fails it is read as whitespace-separated
// numbers (the free-format variant). The two readings agree whenever both succeed, because a
// fixed field that holds exactly one number is also exactly one token. Every error names the
// source, the line number and what was expected there; nothing in this file may crash or
// allocate without bound on hostile input (memory grows only with the text actually read).
#include "core/airfoil/c81.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "base/error.hpp"

namespace rotorcraft::airfoil {

namespace {

constexpr std::size_t kField = 7;        // columns per field
constexpr long long kPerLine = 9;        // values per line after the first (alpha) field
constexpr long long kMaxCount = 100000;  // sanity bound on the header counts

const char* const kLabels[3] = {"CL", "CD", "CM"};
const char* const kCountNames[6] = {"ML", "NL", "MD", "ND", "MM", "NM"};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view trim(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::string_view rtrim(std::string_view s) {
  std::size_t e = s.size();
  while (e > 0 && is_space(s[e - 1])) --e;
  return s.substr(0, e);
}

bool is_blank(std::string_view s) { return trim(s).empty(); }

// Columns [begin, begin + n) of a line, empty past its end (short lines are blank-padded, as a
// Fortran formatted read would see them).
std::string_view columns(std::string_view line, std::size_t begin, std::size_t n) {
  if (begin >= line.size()) return {};
  return line.substr(begin, n);
}

// A short, printable quotation of input text for messages (binary garbage must not end up
// verbatim in an exception message).
std::string quote(std::string_view s) {
  constexpr std::size_t kMax = 80;  // a whole C81 line (at most 70 columns) fits
  std::string q = "'";
  for (std::size_t i = 0; i < s.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    q += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (s.size() > kMax) q += "...";
  return q + "'";
}

std::string column_range(std::size_t begin, std::size_t end_exclusive) {
  return "columns " + std::to_string(begin + 1) + "-" + std::to_string(end_exclusive);
}

enum class NumberStatus { ok, not_number, not_finite };

// A Fortran-style real: optional sign, digits with optional decimal point, optional exponent
// with E or D. Integers ("-180") are accepted as themselves: F7.3's implied decimal point for
// fields without one is not applied (no C81 file in circulation relies on it).
NumberStatus parse_number(std::string_view t, double& out) {
  constexpr std::size_t kMaxChars = 40;
  if (t.empty() || t.size() > kMaxChars) return NumberStatus::not_number;
  char buf[kMaxChars];
  std::size_t n = 0;
  std::size_t i = 0;
  if (t[0] == '+') {  // std::from_chars does not take a leading '+'
    i = 1;
    if (i == t.size() || t[i] == '+' || t[i] == '-') return NumberStatus::not_number;
  }
  for (; i < t.size(); ++i) buf[n++] = (t[i] == 'd' || t[i] == 'D') ? 'e' : t[i];
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(buf, buf + n, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range && ptr == buf + n) return NumberStatus::not_finite;
  if (ec != std::errc() || ptr != buf + n) return NumberStatus::not_number;
  if (!std::isfinite(v)) return NumberStatus::not_finite;  // "nan", "inf" parse but are refused
  out = v;
  return NumberStatus::ok;
}

struct Token {
  std::string_view text;
  std::size_t begin;  // 0-based column
};

std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t b = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > b) tokens.push_back({line.substr(b, i - b), b});
  }
  return tokens;
}

struct Line {
  std::string_view text;
  int number;  // 1-based
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t b = 0;
  int number = 1;
  while (b < text.size()) {
    std::size_t e = text.find('\n', b);
    if (e == std::string_view::npos) e = text.size();
    std::string_view l = text.substr(b, e - b);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back({l, number++});
    b = e + 1;
  }
  return lines;
}

// Header counts: "  12 81" style. Saturates long digit strings above kMaxCount so the range
// check reports them instead of overflowing.
long long digits_value(std::string_view d) {
  long long v = 0;
  for (char c : d) {
    v = v * 10 + (c - '0');
    if (v > kMaxCount) return kMaxCount + 1;
  }
  return v;
}

bool parse_fixed_header(std::string_view line, std::string& title, long long counts[6]) {
  const std::string_view r = rtrim(line);
  if (r.size() != 30 + 2 * 6) return false;
  for (int k = 0; k < 6; ++k) {
    const std::string_view f = r.substr(30 + 2 * k, 2);
    // Right-justified I2: a digit in the second column, a blank or digit in the first.
    if (!is_digit(f[1]) || !(f[0] == ' ' || is_digit(f[0]))) return false;
    counts[k] = digits_value(trim(f));
  }
  title = std::string(trim(r.substr(0, 30)));
  return true;
}

bool parse_free_header(std::string_view line, std::string& title, long long counts[6]) {
  const std::vector<Token> tokens = tokenize(line);
  if (tokens.size() < 6) return false;
  const std::size_t first = tokens.size() - 6;
  for (int k = 0; k < 6; ++k) {
    std::string_view t = tokens[first + k].text;
    if (t[0] == '+') t.remove_prefix(1);
    if (t.empty() || !std::all_of(t.begin(), t.end(), is_digit)) return false;
    counts[k] = digits_value(t);
  }
  title = std::string(trim(line.substr(0, tokens[first].begin)));
  return true;
}

// "Mach number 3 of 3" or "Mach numbers 1-9 of 12" (1-based, inclusive).
std::string mach_range(long long first, long long last, long long of) {
  std::string s = first == last
                      ? "Mach number " + std::to_string(first)
                      : "Mach numbers " + std::to_string(first) + "-" + std::to_string(last);
  s += " of ";
  s += std::to_string(of);
  return s;
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& source)
      : lines_(split_lines(text)), source_(source) {}

  AirfoilTable run() {
    const Line* header = next_line("a title and six counts ML NL MD ND MM NM on line 1");
    std::string title;
    long long counts[6] = {};
    if (!parse_fixed_header(header->text, title, counts) &&
        !parse_free_header(header->text, title, counts)) {
      fail(header->number, quote(header->text),
           "expected a title in columns 1-30 followed by six counts ML NL MD ND MM NM (2 "
           "columns each in columns 31-42, or whitespace-separated integers)");
    }
    counts_text_ = "counts on line " + std::to_string(header->number) + ": ML NL MD ND MM NM =";
    for (long long c : counts) {
      counts_text_ += ' ';  // (not " " + to_string: GCC 12 warns falsely, -Wrestrict)
      counts_text_ += std::to_string(c);
    }
    for (int k = 0; k < 6; ++k) {
      if (counts[k] < 1 || counts[k] > kMaxCount) {
        fail(header->number,
             std::string(kCountNames[k]) + " = " +
                 (counts[k] > kMaxCount ? "more than " + std::to_string(kMaxCount)
                                        : std::to_string(counts[k])),
             "expected every count to be between 1 and " + std::to_string(kMaxCount) + " (" +
                 counts_text_ + ")");
      }
    }
    CoefficientTable tables[3];
    for (int b = 0; b < 3; ++b) tables[b] = read_block(b, counts[2 * b], counts[2 * b + 1]);
    skip_blank();
    if (pos_ < lines_.size()) {
      fail(lines_[pos_].number, quote(lines_[pos_].text),
           "expected end of file after the CM table (" + counts_text_ + ")");
    }
    if (title.empty()) title = std::filesystem::path(source_).stem().string();
    return AirfoilTable(title, std::move(tables[0]), std::move(tables[1]), std::move(tables[2]),
                        source_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& got, const std::string& expected) const {
    throw InputError(source_ + " line " + std::to_string(line), got, expected);
  }

  void skip_blank() {
    while (pos_ < lines_.size() && is_blank(lines_[pos_].text)) ++pos_;
  }

  // Blank lines between records are tolerated (hand-edited files); running out is an error
  // that says what the missing line should have held.
  const Line* next_line(const std::string& expected) {
    skip_blank();
    if (pos_ >= lines_.size()) {
      const int missing = lines_.empty() ? 1 : lines_.back().number + 1;
      fail(missing, "end of file",
           "expected " + expected + (counts_text_.empty() ? "" : " (" + counts_text_ + ")"));
    }
    return &lines_[pos_++];
  }

  // Reads one line holding `k` values, preceded by the angle of attack (lead_alpha) or by 7
  // blank columns. `out` receives (lead_alpha ? 1 : 0) + k numbers. `describe(i)` names value i
  // of the line for messages; `context` says what the whole line should hold.
  template <class Describe>
  void read_values(const Line& line, bool lead_alpha, long long k, double* out,
                   const std::string& context, const Describe& describe) const {
    const std::size_t n = static_cast<std::size_t>(k) + (lead_alpha ? 1 : 0);
    const std::string_view text = line.text;

    // 1. Fixed 7-column fields. On failure remember why, for the diagnosis in step 3.
    enum class Fixed { ok, lead_not_blank, missing, inner_blank, bad_number, not_finite, trailing };
    Fixed fixed = Fixed::ok;
    std::size_t bad_field = 0;
    std::string_view bad_text;
    const std::size_t first_field = lead_alpha ? 0 : 1;
    const std::size_t end_column = (first_field + n) * kField;
    if (!lead_alpha && !is_blank(columns(text, 0, kField))) {
      fixed = Fixed::lead_not_blank;
      bad_text = trim(columns(text, 0, kField));
    }
    for (std::size_t f = first_field; fixed == Fixed::ok && f < first_field + n; ++f) {
      const std::string_view t = trim(columns(text, f * kField, kField));
      bad_field = f;
      bad_text = t;
      if (t.empty()) {
        fixed = Fixed::missing;
      } else if (std::any_of(t.begin(), t.end(), is_space)) {
        fixed = Fixed::inner_blank;  // not a fixed-format line at all
      } else {
        const NumberStatus s = parse_number(t, out[f - first_field]);
        if (s == NumberStatus::not_finite) fixed = Fixed::not_finite;
        if (s == NumberStatus::not_number) fixed = Fixed::bad_number;
      }
    }
    if (fixed == Fixed::ok && !is_blank(columns(text, end_column, text.size()))) {
      fixed = Fixed::trailing;
      bad_text = trim(columns(text, end_column, text.size()));
    }
    if (fixed == Fixed::ok) return;

    // 2. Whitespace-separated numbers.
    const std::vector<Token> tokens = tokenize(text);
    std::size_t first_bad_token = tokens.size();
    NumberStatus first_bad_status = NumberStatus::ok;
    for (std::size_t i = 0; i < tokens.size() && first_bad_token == tokens.size(); ++i) {
      double v = 0.0;
      const NumberStatus s = parse_number(tokens[i].text, v);
      if (s != NumberStatus::ok) {
        first_bad_token = i;
        first_bad_status = s;
      } else if (i < n) {
        out[i] = v;
      }
    }
    const bool tokens_are_numbers = first_bad_token == tokens.size();
    if (tokens_are_numbers && tokens.size() == n) return;

    // 3. Neither reading works: explain, preferring the reading the line seems to follow.
    const std::string field_columns = column_range(bad_field * kField, (bad_field + 1) * kField);
    const auto what = [&](std::size_t f) { return describe(f - first_field) + "; "; };
    if (fixed == Fixed::bad_number || fixed == Fixed::not_finite) {
      // A clean field (no inner blanks) that is not a number: a fixed-format line, bad value.
      fail(line.number, quote(bad_text),
           std::string(fixed == Fixed::not_finite ? "expected a finite number in "
                                                  : "expected a number in ") +
               field_columns + " (" + what(bad_field) + context + ")");
    }
    if (tokens_are_numbers) {
      // Clean numbers, wrong number of them: a short or long line, or wrong header counts.
      fail(line.number, std::to_string(tokens.size()) + (tokens.size() == 1 ? " value" : " values"),
           "expected " + std::to_string(n) + " (" + context + "; " + counts_text_ + ")");
    }
    switch (fixed) {
      case Fixed::lead_not_blank:
        fail(line.number, quote(bad_text) + " in columns 1-7",
             "expected 7 blank columns (" + context + "; " + counts_text_ + ")");
      case Fixed::missing:
        fail(line.number, "blank " + field_columns,
             "expected a number there (" + what(bad_field) + context + "; " + counts_text_ + ")");
      case Fixed::trailing:
        fail(line.number, quote(bad_text) + " after column " + std::to_string(end_column),
             "expected nothing after the last value (" + context + "; " + counts_text_ + ")");
      default: {
        const Token& t = tokens[first_bad_token];
        fail(line.number, quote(t.text),
             std::string(first_bad_status == NumberStatus::not_finite
                             ? "expected a finite number in "
                             : "expected a number in ") +
                 column_range(t.begin, t.begin + t.text.size()) + " (" +
                 (first_bad_token < n ? describe(first_bad_token) + "; " : std::string()) +
                 context + ")");
      }
    }
  }

  CoefficientTable read_block(int b, long long nm, long long na) {
    const std::string label = kLabels[b];
    CoefficientTable table;
    std::vector<int> mach_lines;
    double buf[kPerLine + 1];

    // Mach numbers: 9 per line, each line starting with 7 blank columns.
    for (long long done = 0; done < nm;) {
      const long long k = std::min(kPerLine, nm - done);
      const std::string context =
          label + " table: 7 blank columns then " + mach_range(done + 1, done + k, nm);
      const Line* line = next_line(context);
      read_values(*line, false, k, buf, context, [&](std::size_t i) {
        return "Mach number " + std::to_string(done + 1 + static_cast<long long>(i)) + " of " +
               std::to_string(nm);
      });
      for (long long i = 0; i < k; ++i) {
        table.mach.push_back(buf[i]);
        mach_lines.push_back(line->number);
      }
      done += k;
    }
    for (std::size_t j = 0; j < table.mach.size(); ++j) {
      if (table.mach[j] < 0.0) {
        fail(mach_lines[j], "Mach " + to_text(table.mach[j]),
             "expected Mach numbers >= 0 in the " + label + " table");
      }
      if (j > 0 && table.mach[j] <= table.mach[j - 1]) {
        fail(mach_lines[j],
             "Mach " + to_text(table.mach[j]) + " after " + to_text(table.mach[j - 1]),
             "expected strictly increasing Mach numbers in the " + label + " table");
      }
    }

    // Alpha rows: alpha then the first 9 values, continued after 7 blank columns.
    std::vector<double> values;  // row-major, grows only with lines actually read
    for (long long i = 0; i < na; ++i) {
      const std::string row =
          label + " table, alpha row " + std::to_string(i + 1) + " of " + std::to_string(na);
      for (long long done = 0; done < nm;) {
        const long long k = std::min(kPerLine, nm - done);
        const bool lead = done == 0;
        const std::string context = row +
                                    (lead ? ": the angle of attack (degrees) then "
                                          : ", continued: 7 blank columns then ") +
                                    label + " at " + mach_range(done + 1, done + k, nm);
        const Line* line = next_line(context);
        read_values(*line, lead, k, buf, context, [&](std::size_t v) {
          if (lead && v == 0) return std::string("the angle of attack");
          const long long j = done + static_cast<long long>(v) - (lead ? 1 : 0);
          return label + " at Mach " + to_text(table.mach[static_cast<std::size_t>(j)]);
        });
        const double* v = buf;
        if (lead) {
          const double alpha = *v++;
          if (!table.alpha_deg.empty() && alpha <= table.alpha_deg.back()) {
            fail(line->number,
                 "alpha " + to_text(alpha) + " after " + to_text(table.alpha_deg.back()),
                 "expected strictly increasing angles of attack in the " + label + " table");
          }
          table.alpha_deg.push_back(alpha);
        }
        values.insert(values.end(), v, v + k);
        done += k;
      }
    }
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    table.values = Eigen::Map<const RowMajor>(values.data(), na, nm);
    return table;
  }

  std::vector<Line> lines_;
  std::size_t pos_ = 0;
  std::string source_;
  std::string counts_text_;
};

// One 7-column field: the requested decimals if they fit, fewer otherwise, an exponent form as
// a last resort, so that the columns never shift (a shifted column would corrupt every later
// value on the line for a fixed-format reader).
std::string field(double v, int decimals) {
  char buf[400];  // %f of the largest double is about 310 characters
  int n = 0;
  for (int d = decimals; d >= 0; --d) {
    n = std::snprintf(buf, sizeof buf, "%7.*f", d, v);
    if (n > 0 && n <= static_cast<int>(kField)) break;
  }
  for (int d = 1; d >= 0 && !(n > 0 && n <= static_cast<int>(kField)); --d) {
    n = std::snprintf(buf, sizeof buf, "%7.*e", d, v);
  }
  std::string text(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(kField))));
  // Values that round to zero are written " 0.0000", not "-0.0000", so that a second
  // write/read cycle reproduces the file exactly.
  const std::size_t mantissa_end = text.find_first_of("eE");
  if (text.find_first_of("123456789") >= mantissa_end) {
    const std::size_t minus = text.find('-');
    if (minus < mantissa_end) text[minus] = ' ';
  }
  return text;
}

constexpr int kGridDecimals = 3;   // alpha (deg) and Mach: F7.3 where it fits
constexpr int kValueDecimals = 4;  // coefficients: F7.4 where it fits

// The written grid must read back strictly increasing, or the file would be rejected.
void check_written_grid(const std::vector<double>& g, const std::string& key) {
  double previous = 0.0;
  std::string previous_text;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const std::string text = field(g[i], kGridDecimals);
    double v = 0.0;
    parse_number(trim(text), v);
    if (i > 0 && v <= previous) {
      throw InputError(key + "[" + std::to_string(i) + "]", to_text(g[i]),
                       "expected grid values that stay strictly increasing when written to "
                       "7-column C81 fields (written as" +
                           text + " after" + previous_text + ")");
    }
    previous = v;
    previous_text = text;
  }
}

void write_row(std::string& out, const std::string& lead, const double* values, std::size_t n,
               std::size_t stride, int decimals) {
  constexpr auto per_line = static_cast<std::size_t>(kPerLine);
  for (std::size_t done = 0; done < n; done += per_line) {
    out += done == 0 ? lead : std::string(kField, ' ');
    for (std::size_t j = done; j < std::min(n, done + per_line); ++j) {
      out += field(values[j * stride], decimals);
    }
    out += '\n';
  }
}

}  // namespace

AirfoilTable parse_c81(const std::string& text, const std::string& source) {
  return Parser(text, source).run();
}

AirfoilTable read_c81(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, "a directory", "expected a readable C81 airfoil table file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path,
                     std::string("a file that cannot be opened (") + std::strerror(errno) + ")",
                     "expected a readable C81 airfoil table file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw InputError(path, "a read error", "expected a readable C81 airfoil table file");
  }
  return parse_c81(text.str(), path);
}

std::string format_c81(const AirfoilTable& table) {
  const CoefficientTable* tables[3] = {&table.cl(), &table.cd(), &table.cm()};
  const char* names[3] = {"cl", "cd", "cm"};
  const std::string key = "format_c81 table '" + table.name() + "'";
  bool wide = false;
  for (int b = 0; b < 3; ++b) {
    const CoefficientTable& t = *tables[b];
    if (t.alpha_deg.empty() || t.mach.empty() ||
        t.values.rows() != static_cast<Eigen::Index>(t.alpha_deg.size()) ||
        t.values.cols() != static_cast<Eigen::Index>(t.mach.size())) {
      throw InputError(key + " " + names[b], "an empty or inconsistent table",
                       "expected a table built by AirfoilTable's constructor");
    }
    check_written_grid(t.alpha_deg, key + " " + names[b] + " alpha_deg");
    check_written_grid(t.mach, key + " " + names[b] + " mach");
    wide = wide || t.alpha_deg.size() > 99 || t.mach.size() > 99;
  }

  // Title: 30 columns; control characters would break the line structure.
  std::string title = table.name().substr(0, 30);
  for (char& c : title) {
    if (static_cast<unsigned char>(c) < 32 || c == 127) c = ' ';
  }
  title.resize(30, ' ');

  std::string out = title;
  char buf[32];
  for (int b = 0; b < 3; ++b) {
    // Counts above 99 do not fit the I2 fields: write the whitespace-separated variant of the
    // header (read back by parse_c81; documented in docs/airfoil-tables.md).
    const std::size_t counts[2] = {tables[b]->mach.size(), tables[b]->alpha_deg.size()};
    for (std::size_t c : counts) {
      std::snprintf(buf, sizeof buf, wide ? " %zu" : "%2zu", c);
      out += buf;
    }
  }
  out += '\n';

  for (int b = 0; b < 3; ++b) {
    const CoefficientTable& t = *tables[b];
    write_row(out, std::string(kField, ' '), t.mach.data(), t.mach.size(), 1, kGridDecimals);
    // values is column-major (Eigen default): row i, column j at data()[i + j * rows].
    const auto rows = static_cast<std::size_t>(t.values.rows());
    for (std::size_t i = 0; i < t.alpha_deg.size(); ++i) {
      write_row(out, field(t.alpha_deg[i], kGridDecimals), t.values.data() + i, t.mach.size(), rows,
                kValueDecimals);
    }
  }
  return out;
}

void write_c81(const AirfoilTable& table, const std::string& path) {
  const std::string text = format_c81(table);  // validate before touching the file
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw InputError(
        path,
        std::string("a path that cannot be opened for writing (") + std::strerror(errno) + ")",
        "expected a writable file path for the C81 table");
  }
  out << text;
  out.close();
  if (!out) {
    throw InputError(path, "a write error", "expected a writable file path for the C81 table");
  }
}

}  // namespace rotorcraft::airfoil
