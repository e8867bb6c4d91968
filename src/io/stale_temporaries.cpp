#include "io/stale_temporaries.h"

#include <signal.h>

#include <cerrno>
#include <map>
#include <set>
#include <string>
#include <system_error>

namespace limner {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kMarker = ".limner-tmp-";

bool all_digits(std::string_view text) {
  return !text.empty() && text.size() < 10 && text.find_first_not_of("0123456789") == std::string_view::npos;
}

// kill(pid, 0) sends nothing; it fails with ESRCH when no such process exists
// (EPERM means one exists under another user).
bool process_running(long pid) { return ::kill(pid_t(pid), 0) == 0 || errno == EPERM; }

}  // namespace

size_t remove_stale_temporaries(const std::vector<fs::path>& destinations) {
  std::map<fs::path, std::set<std::string>> names_by_folder;  // folder → destination file names
  for (const fs::path& destination : destinations)
    names_by_folder[destination.parent_path()].insert(destination.filename().string());
  size_t removed = 0;
  for (const auto& [folder, names] : names_by_folder) {
    std::error_code error;
    fs::directory_iterator entries(folder.empty() ? fs::path(".") : folder, error);
    if (error) continue;
    for (const fs::directory_entry& entry : entries) {
      // ".STEM.limner-tmp-PID-N.EXT" → STEM + ".EXT" must be one of ours, PID not running.
      const std::string name = entry.path().filename().string();
      const size_t marker = name.rfind(kMarker);
      if (name.empty() || name[0] != '.' || marker == std::string::npos || marker < 1) continue;
      const std::string_view rest = std::string_view(name).substr(marker + kMarker.size());
      const size_t dash = rest.find('-');
      if (dash == std::string_view::npos) continue;
      const size_t dot = rest.find('.', dash);
      const std::string_view pid = rest.substr(0, dash);
      const std::string_view counter = rest.substr(dash + 1, dot == std::string_view::npos ? std::string_view::npos : dot - dash - 1);
      if (!all_digits(pid) || !all_digits(counter)) continue;
      const std::string extension = dot == std::string_view::npos ? std::string() : std::string(rest.substr(dot));
      const std::string destination = name.substr(1, marker - 1) + extension;
      if (!names.count(destination) || process_running(std::stol(std::string(pid)))) continue;
      if (entry.is_regular_file(error) && fs::remove(entry.path(), error)) ++removed;
    }
  }
  return removed;
}

}  // namespace limner
