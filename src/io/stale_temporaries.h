// Temporary files that a killed limner left behind: AtomicOutputPath names
// them ".STEM.limner-tmp-PID-N.EXT" next to their destination, and a process
// killed with SIGKILL (or by a power cut) cannot remove its own. A resumed
// sequence (--skip-existing) removes those of its own frames whose process
// no longer runs; a temporary of a live process, or of another name, is kept.
#pragma once

#include <filesystem>
#include <vector>

namespace limner {

// Removes the stale temporaries of `destinations`; returns how many it removed.
size_t remove_stale_temporaries(const std::vector<std::filesystem::path>& destinations);

}  // namespace limner
