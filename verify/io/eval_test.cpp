// The CSV contract of `ominus eval`.
#include <gtest/gtest.h>

#include <sstream>

#include "io/csv.hpp"
#include "io/eval.hpp"
#include "ominus/compose.hpp"
#include "ominus/implementation.hpp"

namespace ominus::verify {
namespace {

struct EvalRun {
  int status;
  std::string out, err;
};

EvalRun run(const std::string& input, EvalOptions options) {
  std::istringstream in(input);
  std::ostringstream out, err;
  const int status = eval(in, out, err, options);
  return {status, out.str(), err.str()};
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream s(text);
  for (std::string line; std::getline(s, line);) result.push_back(line);
  return result;
}

std::vector<double> numbers_after(const std::string& line, std::size_t skip, std::size_t count) {
  const auto fields = csv::split(line);
  std::vector<double> values;
  std::string reason;
  for (std::size_t i = skip; i < skip + count; ++i) {
    double v = 0;
    EXPECT_TRUE(csv::parse_number(fields.at(i), v, reason)) << reason;
    values.push_back(v);
  }
  return values;
}

TEST(Eval, InverseHeaderPassesExtraColumnsThroughFirst) {
  const EvalRun r = run("case_class,x,y,z,psi,theta,phi,note\ngeneric,1,2,3,0.1,0.2,0.3,n1\n",
                        {.implementation = "reference", .operation = Operation::inverse, .jacobian = true});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u);
  std::string expected = "case_class,note,x,y,z,psi,theta,phi,x_inv,y_inv,z_inv,psi_inv,theta_inv,phi_inv";
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 6; ++j) expected += ",J" + std::to_string(i) + std::to_string(j);
  EXPECT_EQ(out[0], expected + ",status,cos_pitch");
  EXPECT_EQ(out[1].rfind("generic,n1,1,2,3,0.10000000000000001,", 0), 0u) << out[1];
  EXPECT_EQ(csv::split(out[1]).size(), 2u + 6 + 6 + 36 + 2);
}

TEST(Eval, InverseValuesRoundTripWith17Digits) {
  const EvalRun r = run("x,y,z,psi,theta,phi\n1,2,3,0.1,0.2,0.3\n",
                        {.implementation = "reference", .operation = Operation::inverse, .jacobian = true});
  ASSERT_EQ(r.status, 0);
  const auto out = lines(r.out);
  Pose t;
  t << 1, 2, 3, 0.1, 0.2, 0.3;
  Jacobian J;
  const PoseResult expected = find_implementation("reference")->inverse(t, &J);
  const auto inverse = numbers_after(out[1], 6, 6);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(inverse[static_cast<std::size_t>(i)], expected.pose[i]);  // bit-exact
  const auto jacobian = numbers_after(out[1], 12, 36);
  for (int k = 0; k < 36; ++k) EXPECT_EQ(jacobian[static_cast<std::size_t>(k)], J(k / 6, k % 6));
  const auto fields = csv::split(out[1]);
  EXPECT_EQ(fields.at(48), "ok");
  EXPECT_EQ(numbers_after(out[1], 49, 1)[0], expected.cos_pitch);
}

TEST(Eval, WithoutJacobianFlagOmitsJ) {
  const EvalRun r = run("x,y,z,psi,theta,phi\n1,2,3,0.1,0.2,0.3\n",
                        {.implementation = "reference", .operation = Operation::inverse, .jacobian = false});
  EXPECT_EQ(lines(r.out)[0], "x,y,z,psi,theta,phi,x_inv,y_inv,z_inv,psi_inv,theta_inv,phi_inv,status,cos_pitch");
}

TEST(Eval, ComposeColumnsAndValues) {
  const EvalRun r = run("x1,y1,z1,psi1,theta1,phi1,x2,y2,z2,psi2,theta2,phi2\n1,2,3,0.1,0.2,0.3,-1,0.5,2,1,-0.4,2\n",
                        {.implementation = "reference", .operation = Operation::compose, .jacobian = false});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = lines(r.out);
  const auto header = csv::split(out[0]);
  ASSERT_EQ(header.size(), 12u + 6 + 36 + 36 + 1);
  EXPECT_EQ(header[12], "x3");
  EXPECT_EQ(header[18], "J1_11");
  EXPECT_EQ(header[54], "J2_11");
  EXPECT_EQ(header.back(), "status");
  Pose t1, t2;
  t1 << 1, 2, 3, 0.1, 0.2, 0.3;
  t2 << -1, 0.5, 2, 1, -0.4, 2;
  Jacobian J1, J2;
  const PoseResult expected = find_implementation("reference")->compose(t1, t2, &J1, &J2);
  const auto values = numbers_after(out[1], 12, 6 + 72);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(values[static_cast<std::size_t>(i)], expected.pose[i]);
  for (int k = 0; k < 36; ++k) {
    EXPECT_EQ(values[static_cast<std::size_t>(6 + k)], J1(k / 6, k % 6));
    EXPECT_EQ(values[static_cast<std::size_t>(42 + k)], J2(k / 6, k % 6));
  }
}

TEST(Eval, BadLinesAreReportedWithTheirNumberAndTheRestIsProcessed) {
  const EvalRun r = run("x,y,z,psi,theta,phi\n1,2,3,0,0,0\n1,2,abc,0,0,0\n1,2,3\n\n4,5,6,0,0,0\n1,2,3,0,0,1e999\n",
                        {.implementation = "reference", .operation = Operation::inverse, .jacobian = false});
  EXPECT_EQ(r.status, 1);
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].rfind("1,2,3,", 0), 0u);
  EXPECT_EQ(out[2].rfind("4,5,6,", 0), 0u);
  EXPECT_NE(r.err.find("line 3: column 'z': not a number: 'abc'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 4: expected 6 fields, found 3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 7: column 'phi': out of the range of double"), std::string::npos) << r.err;
}

TEST(Eval, CrlfLineEndsAreAccepted) {
  const EvalRun r = run("x,y,z,psi,theta,phi\r\n1,2,3,0,0,0\r\n",
                        {.implementation = "reference", .operation = Operation::inverse, .jacobian = false});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.out).size(), 2u);
}

TEST(Eval, NonFiniteInputIsAValidLineWithInvalidInputStatus) {
  const EvalRun r = run("x,y,z,psi,theta,phi\nnan,2,3,0,0,0\n",
                        {.implementation = "reference", .operation = Operation::inverse, .jacobian = false});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(lines(r.out)[1].find(",invalid_input,"), std::string::npos);
}

TEST(Eval, UnusableInputsAreRefused) {
  const EvalOptions inverse{.implementation = "reference", .operation = Operation::inverse, .jacobian = false};
  EXPECT_EQ(run("", inverse).status, 2);
  EXPECT_EQ(run("x,y,z,psi,theta\n", inverse).status, 2);
  EXPECT_EQ(run("x,x,y,z,psi,theta,phi\n", inverse).status, 2);
  EXPECT_EQ(run("x,y,z,psi,theta,phi\n", {.implementation = "nope", .operation = Operation::inverse, .jacobian = false})
                .status,
            2);
}

TEST(Eval, OracleIsAvailableForBothOperations) {
  const EvalRun inverse = run("x,y,z,psi,theta,phi\n1,2,3,0.1,0.2,0.3\n",
                              {.implementation = "oracle", .operation = Operation::inverse, .jacobian = true});
  EXPECT_EQ(inverse.status, 0) << inverse.err;
  const EvalRun compose_run =
      run("x1,y1,z1,psi1,theta1,phi1,x2,y2,z2,psi2,theta2,phi2\n0,0,0,0,0,0,1,2,3,0.1,0.2,0.3\n",
          {.implementation = "oracle", .operation = Operation::compose, .jacobian = false});
  EXPECT_EQ(compose_run.status, 0) << compose_run.err;
}

TEST(Csv, NumbersParseStrictly) {
  double v = 0;
  std::string reason;
  EXPECT_TRUE(csv::parse_number("+1.5", v, reason));
  EXPECT_EQ(v, 1.5);
  EXPECT_TRUE(csv::parse_number("-0x1p-3", v, reason));
  EXPECT_EQ(v, -0.125);
  EXPECT_TRUE(csv::parse_number("1e-310", v, reason));  // subnormal
  for (const char* bad : {"", "1.5x", "--1", "+-1", "1,5", "0x", "e5"})
    EXPECT_FALSE(csv::parse_number(bad, v, reason)) << bad;
}

}  // namespace
}  // namespace ominus::verify
