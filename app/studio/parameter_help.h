// What each plant parameter is, for the panel's tooltips: the unit and one line of
// meaning, after the paper's Table I and docs/model.md. The paper's model is in
// normalised units except where it names them (seconds, N m through the link); "model
// units" says so. One entry per name of parameter_names() (a test checks it).
#pragma once

#include <string_view>

namespace has::studio {

struct ParameterHelp {
  std::string_view name, unit, description;
};

// Null for a name without an entry.
const ParameterHelp* parameter_help(std::string_view name);

}  // namespace has::studio
