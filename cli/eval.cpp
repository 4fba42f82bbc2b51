#include "eval.hpp"

#include <array>
#include <functional>
#include <istream>
#include <ostream>
#include <string_view>
#include <vector>

#include "csv.hpp"
#include "ominus/compose.hpp"
#include "ominus/implementation.hpp"
#include "ominus/nonfinite.hpp"
#include "ominus/oracle.hpp"

namespace ominus::cli {
namespace {

using InverseFn = std::function<PoseResult(const Pose&, Jacobian*)>;
using ComposeFn = std::function<PoseResult(const Pose&, const Pose&, Jacobian*, Jacobian*)>;

Status oracle_status(double cos_pitch) { return cos_pitch > 0 ? Status::ok : Status::singular; }

PoseResult oracle_inverse(const Pose& t, Jacobian* J) {
  if (!all_finite(t)) return invalid_input_result(J);
  const oracle::Inverse o = oracle::inverse(t);
  if (J != nullptr) *J = o.J_inv_t;
  return {o.pose, o.cos_pitch, oracle_status(o.cos_pitch)};
}

PoseResult oracle_compose(const Pose& t1, const Pose& t2, Jacobian* J1, Jacobian* J2) {
  if (!all_finite(t1) || !all_finite(t2)) {
    invalid_input_result(J2);
    return invalid_input_result(J1);
  }
  const oracle::Compose o = oracle::compose(t1, t2);
  *J1 = o.J_compose_t1;
  *J2 = o.J_compose_t2;
  return {o.pose, o.cos_pitch, oracle_status(o.cos_pitch)};
}

const std::array<std::string_view, 6> kPoseColumns = {"x", "y", "z", "psi", "theta", "phi"};

std::vector<std::string> pose_columns(std::string_view suffix) {
  std::vector<std::string> names;
  for (auto c : kPoseColumns) names.push_back(std::string(c) + std::string(suffix));
  return names;
}

void append_jacobian_header(std::string& out, std::string_view prefix) {
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 6; ++j) {
      out += ',';
      out += prefix;
      out += std::to_string(i);
      out += std::to_string(j);
    }
}

void append_pose(std::string& out, const Pose& t) {
  for (int i = 0; i < 6; ++i) {
    out += ',';
    csv::append_number(out, t[i]);
  }
}

void append_jacobian(std::string& out, const Jacobian& J) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      out += ',';
      csv::append_number(out, J(i, j));
    }
}

// Where each input pose column and each passed-through column sit in a record.
struct Layout {
  std::vector<std::size_t> pose_fields;  // inverse: 6, compose: 12
  std::vector<std::size_t> passthrough_fields;
  std::size_t field_count = 0;
};

bool make_layout(const std::vector<std::string_view>& header, const std::vector<std::string>& wanted, Layout& layout,
                 std::string& reason) {
  layout.field_count = header.size();
  layout.pose_fields.assign(wanted.size(), header.size());
  for (std::size_t f = 0; f < header.size(); ++f) {
    bool is_pose = false;
    for (std::size_t w = 0; w < wanted.size(); ++w) {
      if (header[f] != wanted[w]) continue;
      if (layout.pose_fields[w] != header.size()) {
        reason = "column '" + wanted[w] + "' appears twice";
        return false;
      }
      layout.pose_fields[w] = f;
      is_pose = true;
    }
    if (!is_pose) layout.passthrough_fields.push_back(f);
  }
  for (std::size_t w = 0; w < wanted.size(); ++w)
    if (layout.pose_fields[w] == header.size()) {
      reason = "missing column '" + wanted[w] + "'";
      return false;
    }
  return true;
}

}  // namespace

int eval(std::istream& in, std::ostream& out, std::ostream& errors, const EvalOptions& options) {
  const bool compose_op = options.operation == Operation::compose;
  InverseFn inverse_fn;
  ComposeFn compose_fn;
  if (options.implementation == "oracle") {
    inverse_fn = oracle_inverse;
    compose_fn = oracle_compose;
  } else if (const Implementation* impl = find_implementation(options.implementation)) {
    inverse_fn = impl->inverse;
    if (options.implementation == "reference")
      compose_fn = [](const Pose& a, const Pose& b, Jacobian* J1, Jacobian* J2) { return compose(a, b, J1, J2); };
  } else {
    errors << "ominus eval: unknown implementation '" << options.implementation
           << "' (see `ominus list`; `oracle` is also accepted)\n";
    return 2;
  }
  if (compose_op && !compose_fn) {
    errors << "ominus eval: --op compose is provided by `reference` and `oracle` only\n";
    return 2;
  }

  std::vector<std::string> wanted;
  if (compose_op) {
    wanted = pose_columns("1");
    for (auto& c : pose_columns("2")) wanted.push_back(c);
  } else {
    wanted = pose_columns("");
  }

  std::string header_line, line;
  long line_number = 0;
  std::vector<std::string_view> header;  // views into header_line
  while (header.empty() && std::getline(in, header_line)) {
    ++line_number;
    if (!csv::is_blank(header_line)) header = csv::split(header_line);
  }
  if (header.empty()) {
    errors << "ominus eval: empty input: expected a header line naming the columns "
           << (compose_op ? "x1..phi1,x2..phi2" : "x,y,z,psi,theta,phi") << "\n";
    return 2;
  }
  Layout layout;
  std::string reason;
  if (!make_layout(header, wanted, layout, reason)) {
    errors << "ominus eval: line " << line_number << ": bad header: " << reason << "\n";
    return 2;
  }

  std::string text;  // the output, written in large blocks
  for (std::size_t f : layout.passthrough_fields) {
    text += header[f];
    text += ',';
  }
  for (std::size_t w = 0; w < wanted.size(); ++w) text += (w ? "," : "") + wanted[w];
  for (auto& c : pose_columns(compose_op ? "3" : "_inv")) text += "," + c;
  if (compose_op) {
    append_jacobian_header(text, "J1_");
    append_jacobian_header(text, "J2_");
    text += ",status\n";
  } else {
    if (options.jacobian) append_jacobian_header(text, "J");
    text += ",status,cos_pitch\n";
  }

  int bad_lines = 0;
  std::vector<double> numbers(wanted.size());
  while (std::getline(in, line)) {
    ++line_number;
    if (csv::is_blank(line)) continue;
    const std::vector<std::string_view> fields = csv::split(line);
    bool good = fields.size() == layout.field_count;
    if (!good)
      reason = "expected " + std::to_string(layout.field_count) + " fields, found " + std::to_string(fields.size());
    for (std::size_t w = 0; good && w < wanted.size(); ++w) {
      good = csv::parse_number(fields[layout.pose_fields[w]], numbers[w], reason);
      if (!good) reason = "column '" + wanted[w] + "': " + reason;
    }
    if (!good) {
      ++bad_lines;
      errors << "ominus eval: line " << line_number << ": " << reason << "\n";
      continue;
    }
    for (std::size_t f : layout.passthrough_fields) {
      text += fields[f];
      text += ',';
    }
    for (std::size_t w = 0; w < wanted.size(); ++w) {
      if (w) text += ',';
      csv::append_number(text, numbers[w]);
    }
    const Pose t1 = Eigen::Map<const Pose>(numbers.data());
    if (compose_op) {
      const Pose t2 = Eigen::Map<const Pose>(numbers.data() + 6);
      Jacobian J1, J2;
      const PoseResult r = compose_fn(t1, t2, &J1, &J2);
      append_pose(text, r.pose);
      append_jacobian(text, J1);
      append_jacobian(text, J2);
      text += ',';
      text += to_string(r.status);
    } else {
      Jacobian J;
      const PoseResult r = inverse_fn(t1, options.jacobian ? &J : nullptr);
      append_pose(text, r.pose);
      if (options.jacobian) append_jacobian(text, J);
      text += ',';
      text += to_string(r.status);
      text += ',';
      csv::append_number(text, r.cos_pitch);
    }
    text += '\n';
    if (text.size() > (1u << 16)) {
      out << text;
      text.clear();
    }
  }
  out << text;
  out.flush();
  return bad_lines == 0 ? 0 : 1;
}

}  // namespace ominus::cli
