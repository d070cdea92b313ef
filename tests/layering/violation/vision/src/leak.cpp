// A vision file that reaches into a sibling stage and the composition root: the layering check
// must name both lines.
#include "trot/motion/walk_engine.hpp"
#include "trot/firmware/runtime.hpp"
