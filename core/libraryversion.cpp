#include "core/libraryversion.h"

namespace bebal {

const char* libraryVersion() { return BEBAL_VERSION; }

} // namespace bebal
