#pragma once

#include <string>
#include <vector>

namespace drillcal::paper {

// How a paper value compares with ours.
enum class ReproVerdict {
  kReproduced,     // equal within the paper's printed precision
  kTypo,           // differs by a sign or a single digit of an otherwise matching number
  kNotReproduced,  // cannot be recomputed from the paper's own tables
};

// "reproduced" / "typo" / "not_reproduced".
const char* ReproVerdictName(ReproVerdict v);

// One recomputed number (or tuple) of the paper.
struct ReproductionItem {
  std::string item;           // what is recomputed, from which table
  std::vector<double> paper;  // the paper's value(s); empty when the paper states no number
  std::vector<double> ours;   // our value(s), same order
  ReproVerdict verdict = ReproVerdict::kReproduced;
  std::string reason;  // one line: why this verdict
};

// Every number of the paper that can be recomputed from its own tables, in paper order.
std::vector<ReproductionItem> ReproducePaper();

// Parts of ReproducePaper (section 4.1 calibration; section 4.2 base detection).
std::vector<ReproductionItem> ReproduceCalibration();
std::vector<ReproductionItem> ReproduceBaseDetection();

// Classifies `ours` against a paper value printed with `decimals` decimals: reproduced when
// |diff| <= tol; a typo when flipping the sign, correcting one digit other than the last, or
// swapping two neighbouring digits makes the printed value agree within `tol`; otherwise not
// reproduced.
ReproVerdict ClassifyNumber(double paper, double ours, int decimals, double tol, std::string* why);

// The Markdown document docs/REPRODUCTION.md (generated, not typed).
std::string ReproductionMarkdown(const std::vector<ReproductionItem>& items);

}  // namespace drillcal::paper
