// `solwave diff`: two printouts compared as tables, not as text. Runs are
// matched by order (their headers compared), TIMESTEP tables by timestep,
// values by particle; both dialects are read, so the gfortran and the f2c
// printouts of one deck are the same printout.
#pragma once

#include <ostream>
#include <string>

#include "printout/printout_reader.hpp"

namespace solwave::tools {

struct DiffOptions {
  double tolerance = 0;  // absolute; numbers within it are the same
};

// Two printed values are the same when both are numbers within the
// tolerance (-0 is 0: gfortran "-0.00000" is libf2c ".00000"), both
// overflowed (all asterisks), both NaN of any sign or spelling, or both an
// infinity of one sign.
bool same_value(const printout::Value& a, const printout::Value& b, double tolerance);

// Writes the report (nothing when the printouts are the same and quiet is
// set; see diff_command) and returns whether they are the same.
bool diff_printouts(const printout::Printout& a, const std::string& a_name,
                    const printout::Printout& b, const std::string& b_name,
                    const DiffOptions& options, std::ostream& report);

}  // namespace solwave::tools
