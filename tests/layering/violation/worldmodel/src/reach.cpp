// A relative include out of the folder is refused too.
#include "../../vision/src/goal_outline.hpp"
