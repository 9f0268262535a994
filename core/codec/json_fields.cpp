#include "core/codec/json_fields.h"

#include "core/codec/json_codec.h"

namespace drillcal::codec::detail {

UnknownKeys& CurrentUnknownKeys() {
  // initial-exec: the libraries are linked into executables, never dlopen()ed; the default model
  // of position-independent code would call __tls_get_addr and make every binary need ld.so.
  static thread_local UnknownKeys mode __attribute__((tls_model("initial-exec"))) =
      UnknownKeys::kIgnore;
  return mode;
}

nlohmann::json WriteValue(const Rigid3& v) { return JsonFromRigid(v); }

nlohmann::json WriteValue(const Eigen::Matrix<double, 6, 6>& v) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 6; ++c) row.push_back(v(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json WriteValue(const Eigen::MatrixXd& v) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < v.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < v.cols(); ++c) row.push_back(v(r, c));
    rows.push_back(row);
  }
  return rows;
}

void ReadValue(const nlohmann::json& j, Eigen::MatrixXd& out) {
  std::vector<std::vector<double>> rows;
  Decode(j, rows);
  const size_t cols = rows.empty() ? 0 : rows[0].size();
  for (const auto& r : rows) {
    if (r.size() != cols) throw CodecError("expected rows of equal length");
  }
  out.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols));
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t c = 0; c < cols; ++c)
      out(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
  }
}

void ReadValue(const nlohmann::json& j, Rigid3& out) {
  auto r = RigidFromJson(j);
  if (!r) throw CodecError(r.error().message);
  out = *r;
}

void ReadValue(const nlohmann::json& j, Eigen::Matrix<double, 6, 6>& out) {
  std::vector<std::vector<double>> rows;
  Decode(j, rows);
  if (rows.size() != 6) throw CodecError("expected 6 rows of 6 numbers");
  for (int r = 0; r < 6; ++r) {
    if (rows[r].size() != 6) throw CodecError("expected 6 rows of 6 numbers");
    for (int c = 0; c < 6; ++c) out(r, c) = rows[r][c];
  }
}

}  // namespace drillcal::codec::detail
