# Writes OUTPUT, a header that holds INPUT's bytes as the C++ array NAME:
#   cmake -DINPUT=animation.js -DOUTPUT=animation_script.hpp -DNAME=kAnimationScript -P embed_text.cmake
# so that a script stays a file of its own language, read and linted as one
# (port/analysis/animation.js), and is still compiled into the program.
file(READ "${INPUT}" content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${content}")
string(REGEX REPLACE "(('[^']+',){16})" "\\1\n" bytes "${bytes}")
get_filename_component(source "${INPUT}" NAME)
file(WRITE "${OUTPUT}.new"
  "// Made from ${source} at build time by embed_text.cmake; edit ${source}.\n"
  "#pragma once\n\nnamespace solwave::analysis {\n\ninline constexpr char ${NAME}[] = {\n"
  "${bytes}'\\0'};\n\n}  // namespace solwave::analysis\n")
file(RENAME "${OUTPUT}.new" "${OUTPUT}")
