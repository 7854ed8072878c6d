// crossing.cpp: a file that crosses two walls (the solver including the pipeline, and OpenCV outside
// corners/), checked as if it were in offline_tool/src/vap by layout.walls_refuse_a_crossing, and compiled
// with the solver's include root by layout.walls_stop_the_compiler, which expects bake/ not to be found.
#include "bake/bake.h"
#include <opencv2/core.hpp>
