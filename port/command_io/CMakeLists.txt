# The command's input and output (port/command_io/): the files it writes
# (lock, same-file refusal, whole records), the decks it reads and waits
# for, termination signals, and its messages on standard error. Everything
# of solwave that speaks to the operating system's files and streams.
add_library(solwave_command_io
  deck_input.cpp
  diagnostics.cpp
  output_file.cpp
  output_stream.cpp
  signals.cpp
)
target_include_directories(solwave_command_io PUBLIC ${PROJECT_SOURCE_DIR}/port)
# fio: OutputFileError is a fio::PlacedError (its header is this one's).
target_link_libraries(solwave_command_io PUBLIC solwave_fio fmt::fmt PRIVATE solwave_quoting)
