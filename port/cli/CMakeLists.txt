# The solwave command.
add_executable(solwave main.cpp run_command.cpp plot_command.cpp analyze_command.cpp check_command.cpp punch_command.cpp
  diff_command.cpp card_media_options.cpp cards_command.cpp command_options.cpp)
target_link_libraries(solwave PRIVATE solwave_command_io solwave_literal solwave_deck
  solwave_analysis CLI11::CLI11 fmt::fmt)
target_link_libraries(solwave PRIVATE solwave_tools)
target_link_libraries(solwave PRIVATE solwave_cards)
target_sources(solwave PRIVATE animate_command.cpp)
target_link_libraries(solwave PRIVATE solwave_figures)
target_compile_definitions(solwave PRIVATE SOLWAVE_VERSION="${PROJECT_VERSION}")
# At the top of the build tree, where README.md's quick start runs it.
set_target_properties(solwave PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
