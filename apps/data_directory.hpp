#pragma once
// Where the shipped data (models/, scenarios/, experiments/) is, found from the executable so
// that no source-tree path is compiled in: docs/install.md.
#include <filesystem>

namespace freefloat::apps {

/// The folder holding the shipped models/, scenarios/ and experiments/, in this order:
///  1. $FREEFLOAT_DATA_DIR when set (relative to the current directory), which must exist;
///  2. <bindir>/../share/freefloat beside the executable (/proc/self/exe): an installed freefloat;
///  3. the first folder above the executable that holds experiments/, models/ and the
///     CMakeLists.txt of project freefloat: the source tree a build tree inside it came from.
/// Throws std::runtime_error naming what it looked for when none of these is found.
std::filesystem::path dataDirectory();

/// This program's own file (/proc/self/exe): where the data is found from, and what a Slurm
/// job the program writes runs. Throws std::runtime_error naming /proc/self/exe if unreadable.
std::filesystem::path executablePath();

}  // namespace freefloat::apps
