# The command's input and output layer (port/command_io/), in-process.
add_solwave_test(command_io_output_file_test SOURCES output_file_test.cpp
  LIBS solwave_command_io)
