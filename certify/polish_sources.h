#pragma once
// Which of a certificate's runs the mode polish starts from (certificate.h,
// CertifyOptions::polished_starts): the cheapest distinct ones. A run that kept no
// stage, or that stopped where an earlier start had ("same as LABEL"), is no source of
// its own; nor is `excluded` (the run from the ILQG plan, whose plan is polished
// itself: a slot it took was one independent basin fewer, random-2011-095's best).
#include <cstddef>
#include <vector>

#include "certify/certificate.h"

namespace has {

// Indices into `runs`, at most `count`, cheapest first (ties: the earlier start).
// `excluded` may lie past the end (none excluded).
std::vector<std::size_t> cheapest_distinct_runs(const std::vector<CertifyStart>& runs, std::size_t count,
                                                std::size_t excluded);

}  // namespace has
