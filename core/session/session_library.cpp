#include "core/session/session_library.h"

#include "core/session/schema.h"
#include "core/session/session_reader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>

namespace drillcal::session {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool Contains(const std::string& haystack, const std::string& needle) {
  return needle.empty() || Lower(haystack).find(Lower(needle)) != std::string::npos;
}

bool ValidDate(const std::string& d) {
  static const std::regex kDate(R"(^\d{4}-\d{2}-\d{2}(T\d{2}(:\d{2}(:\d{2}(\.\d{1,3})?)?)?Z?)?$)");
  return d.empty() || std::regex_match(d, kDate);
}

bool HasCriteria(const SessionFilter& f) {
  return !f.from_date.empty() || !f.to_date.empty() || !f.cell.empty() || !f.workpiece.empty() ||
         !f.operator_name.empty() || f.verdict.has_value();
}

SessionListing Describe(const std::string& path) {
  SessionListing l;
  l.path = path;
  auto r = SessionReader::Open(path);
  if (!r) {
    l.error = r.error().message;
    return l;
  }
  auto s = (*r)->Session();
  auto counts = (*r)->Counts();
  auto resume = (*r)->Resume();
  if (!s || !counts || !resume) {
    l.error = !s ? s.error().message : !counts ? counts.error().message : resume.error().message;
    return l;
  }
  l.readable = true;
  l.uuid = s->uuid;
  l.created_utc = s->metadata.created_utc;
  l.cell = s->metadata.cell;
  l.workpiece = s->metadata.workpiece;
  l.operator_name = s->metadata.operator_name;
  l.software_version = s->metadata.software_version;
  l.schema_version = (*r)->stored_schema_version();
  l.measurements = counts->measurements;
  l.results = counts->results;
  l.resume = *resume;
  if (auto latest = (*r)->LatestResult(Step::kBaseDetection)) {
    l.verdict = latest->verdict;
    l.verdict_result_id = latest->id;
  }
  return l;
}

bool Matches(const SessionListing& l, const SessionFilter& f) {
  if (!l.readable) return !HasCriteria(f);
  if (!f.from_date.empty() && l.created_utc < f.from_date) return false;
  if (!f.to_date.empty() && l.created_utc.substr(0, f.to_date.size()) > f.to_date) return false;
  if (!Contains(l.cell, f.cell) || !Contains(l.workpiece, f.workpiece) ||
      !Contains(l.operator_name, f.operator_name)) {
    return false;
  }
  if (f.verdict && l.verdict != f.verdict) return false;
  return true;
}

}  // namespace

Status SessionFilter::Validate() const {
  for (const auto* d : {&from_date, &to_date}) {
    if (!ValidDate(*d)) {
      return MakeError(
          ErrorCode::kInvalidArgument,
          "date '" + *d + "' is not YYYY-MM-DD or an ISO 8601 UTC time (2024-05-01T12:30:00Z)");
    }
  }
  return Ok{};
}

Result<std::vector<SessionListing>> ListSessions(const std::string& dir,
                                                 const SessionFilter& filter) {
  namespace fs = std::filesystem;
  if (auto s = filter.Validate(); !s.ok()) return s.error();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return MakeError(ErrorCode::kIo, "'" + dir + "' is not a folder");
  std::vector<std::string> files;
  auto consider = [&](const fs::directory_entry& e) {
    std::error_code ec2;
    if (e.is_regular_file(ec2) && e.path().extension() == kSessionExtension)
      files.push_back(e.path().string());
  };
  if (filter.recursive) {
    for (fs::recursive_directory_iterator
             it(dir, fs::directory_options::skip_permission_denied, ec),
         end;
         !ec && it != end; it.increment(ec)) {
      consider(*it);
    }
  } else {
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) consider(*it);
  }
  if (ec) return MakeError(ErrorCode::kIo, "cannot list '" + dir + "': " + ec.message());
  std::vector<SessionListing> out;
  for (const auto& f : files) {
    SessionListing l = Describe(f);
    if (Matches(l, filter)) out.push_back(std::move(l));
  }
  std::sort(out.begin(), out.end(), [](const SessionListing& a, const SessionListing& b) {
    if (a.created_utc != b.created_utc) return a.created_utc > b.created_utc;
    return a.path < b.path;
  });
  return out;
}

}  // namespace drillcal::session
