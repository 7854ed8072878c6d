// report.h: the --report JSON (offline_tool/README.md, "The report"). Every objective in it can be
// recomputed from its corners, the assignment and the mesh by docs/vap.md alone.
#pragma once

#include "bake/bake.h"

#include <string>

namespace seamless::bake {

std::string report_json(const BakeOptions& options, const vap::Instance& instance, const BakeOutcome& outcome);

}  // namespace seamless::bake
