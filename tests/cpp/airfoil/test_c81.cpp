// C81 reader and writer: hand-written files (fixed and whitespace layouts), round trips, and
// every kind of malformed input (InputError naming the file and line; never a crash).
#include <gtest/gtest.h>

#include <ostream>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/airfoil/c81.hpp"
#include "core/airfoil/naca0012.hpp"
#include "base/error.hpp"

namespace rotorcraft::airfoil {
namespace {

std::string data_file(const std::string& name) {
  return std::string(ROTORCRAFT_TEST_DATA_DIR) + "/c81/" + name;
}

// Half a unit in the last written place of the 7-column fields (F7.3 grid, F7.4 values; alpha
// at or below -100 deg only fits F7.2): the most a value may move in a write/read cycle.
constexpr double kValueTol = 0.5e-4 + 1e-12;
constexpr double kMachTol = 0.5e-3 + 1e-12;
double alpha_tol(double alpha) { return alpha <= -100.0 ? 0.5e-2 + 1e-12 : 0.5e-3 + 1e-12; }

void expect_same_within_field_precision(const CoefficientTable& a, const CoefficientTable& b) {
  ASSERT_EQ(a.alpha_deg.size(), b.alpha_deg.size());
  ASSERT_EQ(a.mach.size(), b.mach.size());
  for (std::size_t i = 0; i < a.alpha_deg.size(); ++i) {
    EXPECT_NEAR(a.alpha_deg[i], b.alpha_deg[i], alpha_tol(a.alpha_deg[i]));
  }
  for (std::size_t j = 0; j < a.mach.size(); ++j) EXPECT_NEAR(a.mach[j], b.mach[j], kMachTol);
  EXPECT_LE((a.values - b.values).cwiseAbs().maxCoeff(), kValueTol);
}

TEST(C81, ReadsFixedFormatWithMoreThanNineMachValuesAndBlankPaddedCounts) {
  // Header counts "12 510 4 3 3": ML=12, NL=5, MD=10, ND=4, MM=3, NM=3 (2-column fields).
  const AirfoilTable t = read_c81(data_file("fixed_12mach.c81"));
  EXPECT_EQ(t.name(), "SAMPLE FIXED 12 MACH");
  ASSERT_EQ(t.cl().mach.size(), 12u);
  ASSERT_EQ(t.cl().alpha_deg.size(), 5u);
  ASSERT_EQ(t.cd().mach.size(), 10u);
  ASSERT_EQ(t.cd().alpha_deg.size(), 4u);
  ASSERT_EQ(t.cm().mach.size(), 3u);
  ASSERT_EQ(t.cm().alpha_deg.size(), 3u);
  EXPECT_DOUBLE_EQ(t.cl().mach[8], 0.75);  // last value of the first Mach line
  EXPECT_DOUBLE_EQ(t.cl().mach[11], 1.0);  // continuation line
  EXPECT_DOUBLE_EQ(t.cd().alpha_deg.front(), -180.0);
  EXPECT_DOUBLE_EQ(t.cd().alpha_deg.back(), 180.0);
  // The file was written from these formulas at F7.4 (exactly representable to 4 decimals).
  for (std::size_t i = 0; i < t.cl().alpha_deg.size(); ++i) {
    for (std::size_t j = 0; j < t.cl().mach.size(); ++j) {
      const double a = t.cl().alpha_deg[i];
      const double m = t.cl().mach[j];
      EXPECT_NEAR(t.cl().values(i, j), 0.1 * a * (1.0 + m), kValueTol) << a << " " << m;
    }
  }
  for (std::size_t i = 0; i < t.cd().alpha_deg.size(); ++i) {
    for (std::size_t j = 0; j < t.cd().mach.size(); ++j) {
      const double a = t.cd().alpha_deg[i];
      const double m = t.cd().mach[j];
      EXPECT_NEAR(t.cd().values(i, j), 0.01 + 1e-4 * std::abs(a) + 0.01 * m, kValueTol);
    }
  }
  EXPECT_NEAR(t.cm().values(2, 2), -0.001 * 20.0 * 0.9, kValueTol);
  // Touching fields ("-10.000-1.0000-1.1000") are read column by column.
  EXPECT_DOUBLE_EQ(t.cl().values(0, 0), -1.0);
  EXPECT_DOUBLE_EQ(t.cl().values(0, 11), -2.0);
}

TEST(C81, ReadsWhitespaceSeparatedVariant) {
  // Wide counts, whitespace-separated values, continuation after 9 values, a blank line,
  // integers, a leading '+', and Fortran D exponents.
  const AirfoilTable t = read_c81(data_file("whitespace.c81"));
  EXPECT_EQ(t.name(), "Whitespace variant sample");
  ASSERT_EQ(t.cl().mach.size(), 11u);
  ASSERT_EQ(t.cl().alpha_deg.size(), 3u);
  EXPECT_DOUBLE_EQ(t.cl().mach[10], 1.0);
  EXPECT_DOUBLE_EQ(t.cl().alpha_deg[2], 4.0);
  EXPECT_DOUBLE_EQ(t.cl().values(0, 10), -0.5);
  EXPECT_DOUBLE_EQ(t.cl().values(2, 9), 0.49);
  EXPECT_DOUBLE_EQ(t.cd().values(0, 0), 0.02);
  EXPECT_DOUBLE_EQ(t.cd().values(1, 1), 0.03);
  ASSERT_EQ(t.cm().mach.size(), 1u);
  EXPECT_DOUBLE_EQ(t.cm().values(1, 0), -0.5);
}

TEST(C81, RoundTripOfTheBuiltInTableKeepsFieldPrecision) {
  const AirfoilTable original = naca0012();
  const std::string text = format_c81(original);
  // Fixed layout: no line longer than 7 + 9 * 7 = 70 columns.
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    EXPECT_LE(end - begin, 70u) << text.substr(begin, end - begin);
    begin = end + 1;
  }
  const AirfoilTable back = parse_c81(text, "naca0012.c81");
  EXPECT_EQ(back.name(), original.name());
  expect_same_within_field_precision(back.cl(), original.cl());
  expect_same_within_field_precision(back.cd(), original.cd());
  expect_same_within_field_precision(back.cm(), original.cm());
  // A second cycle is exact: written values are already at field precision.
  EXPECT_EQ(format_c81(back), text);
}

TEST(C81, WriteThenReadFile) {
  const AirfoilTable original = read_c81(data_file("fixed_12mach.c81"));
  const auto path =
      std::filesystem::temp_directory_path() /
      ("rotorcraft_c81_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       std::to_string(std::random_device{}()) + ".c81");
  write_c81(original, path.string());
  const AirfoilTable back = read_c81(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.name(), original.name());
  expect_same_within_field_precision(back.cl(), original.cl());
  expect_same_within_field_precision(back.cd(), original.cd());
  expect_same_within_field_precision(back.cm(), original.cm());
}

CoefficientTable constant_table(std::vector<double> alpha, std::vector<double> mach, double v) {
  CoefficientTable t{std::move(alpha), std::move(mach), {}};
  t.values = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(t.alpha_deg.size()),
                                       static_cast<Eigen::Index>(t.mach.size()), v);
  return t;
}

TEST(C81, WideValuesKeepTheirColumnsAndLargeCountsUseTheFreeHeader) {
  // 150 angles: more than the 2-column header fields hold; values that need fewer decimals
  // (or an exponent) to fit 7 columns.
  std::vector<double> alpha;
  for (int i = 0; i < 150; ++i) alpha.push_back(-149.0 + 2.0 * i);
  CoefficientTable cl = constant_table(alpha, {0.0, 0.5}, 0.0);
  for (Eigen::Index i = 0; i < cl.values.rows(); ++i) {
    cl.values(i, 0) = -123.456;
    cl.values(i, 1) = 1.5e9;
  }
  const AirfoilTable t("a very long airfoil name that exceeds thirty columns", cl,
                       constant_table({-180.0, 180.0}, {0.0}, 0.01),
                       constant_table({-180.0, 180.0}, {0.0}, -12.3456));
  const AirfoilTable back = parse_c81(format_c81(t), "wide.c81");
  EXPECT_EQ(back.name(), "a very long airfoil name that");  // 30 columns, trimmed
  ASSERT_EQ(back.cl().alpha_deg.size(), 150u);
  EXPECT_NEAR(back.cl().values(3, 0), -123.456, 0.5e-2);  // written as F7.2
  EXPECT_NEAR(back.cl().values(3, 1), 1.5e9, 0.05e9);     // written as 1.5e+09
  EXPECT_NEAR(back.cm().values(0, 0), -12.3456, 0.5e-3);  // written as F7.3
}

TEST(C81, WriterRefusesGridsFinerThanTheFieldPrecision) {
  const AirfoilTable t("fine", constant_table({0.0, 0.0001, 1.0}, {0.0}, 0.0),
                       constant_table({0.0, 1.0}, {0.0}, 0.0),
                       constant_table({0.0, 1.0}, {0.0}, 0.0));
  try {
    format_c81(t);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cl alpha_deg[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(format_c81(AirfoilTable{}), InputError);
}

struct Malformed {
  const char* file;
  int line;
  const char* fragment;  // what the message must say besides file and line
};

// Readable test logs: print the file name rather than the struct's bytes.
void PrintTo(const Malformed& m, std::ostream* os) { *os << m.file; }

class C81Malformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(C81Malformed, ThrowsInputErrorNamingFileAndLine) {
  const Malformed& m = GetParam();
  try {
    read_c81(data_file(m.file));
    FAIL() << m.file << ": no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    const std::string where = std::string(m.file) + " line " + std::to_string(m.line) + ":";
    EXPECT_NE(what.find(where), std::string::npos) << what;
    EXPECT_NE(what.find(m.fragment), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, C81Malformed,
    ::testing::Values(
        Malformed{"bad_number.c81", 5, "got 'abc'; expected a number in columns 8-14"},
        Malformed{"bad_header.c81", 1, "six counts"}, Malformed{"zero_count.c81", 1, "NL = 0"},
        Malformed{"nonmonotonic_alpha.c81", 4, "strictly increasing angles of attack"},
        Malformed{"nonmonotonic_mach.c81", 6, "strictly increasing Mach numbers"},
        Malformed{"truncated.c81", 9, "got end of file"},
        Malformed{"wrong_counts.c81", 6, "got 3 values; expected 4"},
        Malformed{"extra_rows.c81", 14, "expected end of file"},
        Malformed{"nan_value.c81", 8, "expected a finite number in columns 15-21"},
        Malformed{"short_row.c81", 3, "blank columns 22-28"},
        Malformed{"missing_continuation.c81", 5, "expected 7 blank columns"},
        Malformed{"empty.c81", 1, "got end of file"}),
    [](const ::testing::TestParamInfo<Malformed>& info) {
      std::string name = info.param.file;
      return name.substr(0, name.find('.'));
    });

TEST(C81, MissingFileAndDirectoryNameThePath) {
  const std::string missing = data_file("no_such_file.c81");
  try {
    read_c81(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_c81(std::string(ROTORCRAFT_TEST_DATA_DIR)), InputError);
  EXPECT_THROW(write_c81(naca0012(), data_file("no_such_dir/out.c81")), InputError);
}

TEST(C81, HugeCountsWithoutDataFailCleanly) {
  // Counts must not drive allocation: memory grows only with lines actually read.
  const std::string header = "BIG                           99999 99999 99999 99999 99999 99999\n";
  try {
    parse_c81(header + "       0.0 0.1\n", "big.c81");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("big.c81 line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_c81("X 1 1 1 1 1 123456789012345678901234567890\n", "big.c81"), InputError);
}

// Corrupted versions of a valid file must either parse (the change was harmless) or throw
// InputError; anything else (a crash, another exception type) fails the test. Deterministic
// seed so a failure is reproducible.
TEST(C81, RandomCorruptionNeverCrashes) {
  const std::string valid = format_c81(read_c81(data_file("fixed_12mach.c81")));
  std::mt19937 rng(12345);
  const std::string alphabet = " \t\n0123456789.-+eEDdxX\r\x01\xff";
  int rejected = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % text.size();
      switch (rng() % 3) {
        case 0:
          text[pos] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          text.erase(pos, 1 + rng() % 20);
          break;
        default:
          text.insert(pos, 1, alphabet[rng() % alphabet.size()]);
          break;
      }
      if (text.empty()) text.push_back('x');  // (not = "x": GCC 12 -Wrestrict false alarm)
    }
    try {
      parse_c81(text, "fuzz.c81");
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find("fuzz.c81 line "), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(rejected, 100);  // most corruptions are caught, not silently accepted
  // Every truncation of the file, too.
  for (std::size_t n = 0; n + 1 < valid.size(); n += 13) {
    try {
      parse_c81(valid.substr(0, n), "cut.c81");
    } catch (const InputError&) {
    }
  }
}

}  // namespace
}  // namespace rotorcraft::airfoil
