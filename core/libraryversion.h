#pragma once

namespace bebal {

/// The version of the Bebal library this program runs with ("0.2.0"): the project version it
/// was built from. A program built against the headers of one version may compare it with
/// the version it was compiled for (its CMake package's Bebal_VERSION).
[[nodiscard]] const char* libraryVersion();

} // namespace bebal
