#pragma once

// Moved to core/experiment/project.h (issue 10). Kept only for app/studio/documentcontroller.h,
// which another change of issue 10 rewrites: include the core header; delete this one when
// documentcontroller.h does.
#include "core/experiment/project.h"
