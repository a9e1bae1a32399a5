#include "app/smarm/output_file.hpp"

#include "app/smarm/exit_status.hpp"

namespace smarm::cli {

OutputFile open_output(const std::string& option, const std::string& path) {
  try {
    return {option, path, std::make_unique<AtomicFile>(path)};
  } catch (const FileError& e) {
    throw BadInput(option.empty() ? e.what() : option + " " + e.what());
  }
}

void commit(OutputFile& o) {
  try {
    o.file->commit();
  } catch (const FileError& e) {
    throw BadInput(o.option.empty() ? e.what() : o.option + " " + e.what());
  }
}

bool on_standard_output(const std::optional<OutputFile>& csv) {
  return csv && csv->file->is_standard_output();
}

}  // namespace smarm::cli
