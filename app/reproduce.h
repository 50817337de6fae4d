// `hybrid-studio reproduce`: the paper's six runs (Case 1 and 2, each with the motor,
// the pneumatic and the hybrid), Table III beside ours, Fig. 3 and Fig. 4 as PNG, and
// the two studies docs/reproduction.md reports: what the escape from poor optima
// gains over one start from zero, and which order of the printed Wu fits Table III.
#pragma once

#include <ostream>
#include <string>

namespace has {

// Writes everything into `folder` (created if missing); progress goes to `log`.
// Throws OutputError, ModelError or std::runtime_error (figures) naming the problem.
void reproduce_paper(const std::string& folder, std::ostream& log);

}  // namespace has
