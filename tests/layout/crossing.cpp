// crossing.cpp: a file that crosses two walls (the solver including the pipeline, and OpenCV outside
// corners/), checked as if it were in offline_tool/src/vap by layout.walls_refuse_a_crossing. Never compiled.
#include "bake/bake.h"
#include <opencv2/core.hpp>
