# Lessons (docs/lessons.md): reading and checking them, their text made safe to show (Markdown
# through md4c), the claims their steps make about the run, and walking them on the simulator.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MD4C REQUIRED IMPORTED_TARGET md4c-html)
smarm_layer(core/lesson
  SOURCES lesson.cpp lesson_expectation.cpp lesson_markdown.cpp lesson_text.cpp lesson_walk.cpp
  PUBLIC_LINK nlohmann_json::nlohmann_json
  PRIVATE_LINK PkgConfig::MD4C)
