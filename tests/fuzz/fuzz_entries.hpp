// What the fuzz targets do with one input, shared by the libFuzzer binaries (tests/fuzz/*_fuzz)
// and by the regression test that replays the seeds and every crash ever found
// (tests/core/fuzz_regressions_test.cpp). Each returns normally for any input; a crash, a
// sanitizer report or a broken round trip (std::abort) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>

namespace smarm::fuzz {

/// A scenario file's text: parse, validate, and when valid, write and read back the same.
void scenario_text(const std::uint8_t* data, std::size_t size);
/// A preset's document and --set assignments, one per line of the input.
void overrides(const std::uint8_t* data, std::size_t size);
/// A CSV log: read it, and when readable, write and read back the same times.
void csv_log(const std::uint8_t* data, std::size_t size);
/// A sweep shard's CSV, read as `smarm merge` reads it; when accepted, written and read back
/// the same, byte for byte.
void shard(const std::uint8_t* data, std::size_t size);
/// A JSON lesson's text: read and check it, and when accepted, write it and read back the
/// same steps.
void lesson_json(const std::uint8_t* data, std::size_t size);
/// A Markdown lesson's text, the same way.
void lesson_markdown(const std::uint8_t* data, std::size_t size);

}  // namespace smarm::fuzz
