// What every libFuzzer target here shares: the one failure that is a correct
// answer to bad bytes is a located BadInput limner::Error (the app's exit 2);
// anything else escaping — another exception, a RenderFailure — is a finding,
// reported and aborted on so that libFuzzer saves the input. Crashes and
// sanitizer reports abort by themselves (-fno-sanitize-recover).
#pragma once

#include "core/error.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace limner::fuzz {

// Runs `body`; returns normally when it succeeds or throws a BadInput Error.
void expect_only_input_errors(const std::function<void()>& body);

// Prints `what` and aborts: a finding.
[[noreturn]] void finding(const std::string& what);

// A private folder for this fuzzing process (removed at exit).
const std::filesystem::path& scratch_folder();

// Writes `bytes` to scratch_folder()/name, replacing what was there.
std::filesystem::path write_scratch_file(const std::string& name, std::string_view bytes);

// The location errors about the input name: the input as a pseudo-file.
inline SourceLocation input_location(const std::string& label) {
  SourceLocation where;
  where.file = label;
  return where;
}

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace limner::fuzz
