#include "core/codec/json_codec_util.h"

namespace drillcal::codec::detail {

void RethrowUnder(const std::string& key, const CodecError& e) {
  const char* msg = e.what();
  const bool nested = msg[0] == '\'' || msg[0] == '[';
  throw CodecError("'" + key + "'" + (nested ? std::string(" > ") : std::string(": ")) + msg);
}

void RethrowAt(std::size_t index, const CodecError& e) {
  throw CodecError("[" + std::to_string(index) + "]" + (e.what()[0] == '[' ? "" : ": ") + e.what());
}

void Decode(const nlohmann::json& j, double& out) {
  if (!j.is_number())
    throw CodecError(j.is_null() ? "expected a number, got null (NaN or infinity when written?)"
                                 : std::string("expected a number, got ") + j.type_name());
  out = j.get<double>();
  if (!std::isfinite(out)) throw CodecError("number is not finite");
}

void Decode(const nlohmann::json& j, std::int64_t& out) {
  if (!j.is_number_integer())
    throw CodecError(std::string("expected an integer, got ") + j.type_name());
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    throw CodecError("integer out of range");
  out = j.get<std::int64_t>();
}

void Decode(const nlohmann::json& j, int& out) {
  if (!j.is_number_integer())
    throw CodecError(std::string("expected an integer, got ") + j.type_name());
  // get<int64_t>() wraps an unsigned beyond INT64_MAX (18446744073709551615 would read as -1).
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(INT32_MAX))
    throw CodecError("integer out of range");
  const auto v = j.get<std::int64_t>();
  if (v < INT32_MIN || v > INT32_MAX) throw CodecError("integer out of range");
  out = static_cast<int>(v);
}

void Decode(const nlohmann::json& j, bool& out) {
  if (!j.is_boolean())
    throw CodecError(std::string("expected true or false, got ") + j.type_name());
  out = j.get<bool>();
}

void Decode(const nlohmann::json& j, std::string& out) {
  if (!j.is_string()) throw CodecError(std::string("expected a string, got ") + j.type_name());
  out = j.get<std::string>();
}

namespace {
template <int N>
void DecodeFixed(const nlohmann::json& j, Eigen::Matrix<double, N, 1>& out) {
  if (!j.is_array() || j.size() != N)
    throw CodecError("expected a list of " + std::to_string(N) + " numbers");
  for (int i = 0; i < N; ++i) {
    try {
      Decode(j[i], out[i]);
    } catch (const CodecError& e) {
      throw CodecError("[" + std::to_string(i) + "]: " + e.what());
    }
  }
}
}  // namespace

void Decode(const nlohmann::json& j, Eigen::Vector2d& out) { DecodeFixed<2>(j, out); }
void Decode(const nlohmann::json& j, Eigen::Vector3d& out) { DecodeFixed<3>(j, out); }

void Decode(const nlohmann::json& j, std::map<std::string, Eigen::Vector2d>& out) {
  RequireObject(j);
  out.clear();
  for (auto it = j.begin(); it != j.end(); ++it) Get(j, it.key().c_str(), out[it.key()]);
}

nlohmann::json Vec(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }
nlohmann::json Vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json VecList(const std::vector<Eigen::Vector3d>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& p : v) j.push_back(Vec(p));
  return j;
}

nlohmann::json PointMap(const std::map<std::string, Eigen::Vector2d>& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : m) j[k] = Vec(v);
  return j;
}

}  // namespace drillcal::codec::detail
