// One output file of a command: opened before any work, so that a path that cannot be
// written fails at once, and written whole at the end or not at all (core/base/file_io.hpp).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/base/file_io.hpp"

namespace smarm::cli {

struct OutputFile {
  std::string option;  ///< "--csv", "--png", …: what an error names (may be empty).
  std::string path;    ///< "-": standard output.
  std::unique_ptr<AtomicFile> file;
};

/// Opens `path` for `option`; BadInput "OPTION PATH: reason" when it cannot be written.
OutputFile open_output(const std::string& option, const std::string& path);
/// Puts the file in place; BadInput naming the option when that fails.
void commit(OutputFile& o);
/// Whether the samples go to standard output: then the summary goes to standard error and
/// names no file.
bool on_standard_output(const std::optional<OutputFile>& csv);

}  // namespace smarm::cli
