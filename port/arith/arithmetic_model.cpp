#include "arith/arithmetic_model.hpp"

#include <set>
#include <string>

#include "quoting/printable.hpp"

namespace solwave::arith {

namespace {

thread_local const ArithmeticModel* current = nullptr;

const ArithmeticModel& default_model() {
  static const ArithmeticModel model;
  return model;
}

// Text of the spec as a message quotes it (quoting/printable.hpp).
std::string quoted(std::string_view text) { return "\"" + quoting::printable(text) + "\""; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

Rounding parse_rounding(std::string_view option, std::string_view value) {
  if (value == "chop") return Rounding::chop;
  if (value == "round") return Rounding::half_up;
  if (value == "even") return Rounding::nearest_even;
  throw ModelSpecError(std::string(option) + " must be chop, round or even, not " + quoted(value));
}

const char* input_name(InputConversion input) {
  switch (input) {
    case InputConversion::chop: return "chop";
    case InputConversion::round: return "round";
    case InputConversion::divide: return "divide";
  }
  return "round";
}

}  // namespace

std::string ArithmeticModel::spec() const {
  return name + ":arith=" + rounding_name(arithmetic) + ",sqrt=" + rounding_name(sqrt) +
         ",input=" + input_name(input) +
         ",output=" + (output == OutputRounding::half_up ? "up" : "even");
}

ArithmeticModel parse_model(std::string_view spec) {
  const std::size_t colon = spec.find(':');
  const std::string_view machine = spec.substr(0, colon);
  ArithmeticModel model;
  if (machine == "univac1108") {
    model.name = "univac1108";
    model.format = univac1108_single();
  } else if (machine == "ibm360") {
    model.name = "ibm360";
    model.format = ibm360_short();
  } else {
    throw ModelSpecError("the machine must be univac1108 or ibm360, not " + quoted(machine));
  }
  if (colon == std::string_view::npos) return model;
  std::string_view rest = spec.substr(colon + 1);
  std::set<std::string, std::less<>> seen;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    const std::size_t equals = item.find('=');
    if (equals == std::string_view::npos)
      throw ModelSpecError("each option is NAME=VALUE (arith, sqrt, input, output), not " +
                           quoted(item));
    const std::string_view option = trim(item.substr(0, equals));
    const std::string_view value = trim(item.substr(equals + 1));
    if (!seen.insert(std::string(option)).second)
      throw ModelSpecError("option " + quoted(option) + " is given twice");
    if (option == "arith") {
      model.arithmetic = parse_rounding(option, value);
    } else if (option == "sqrt") {
      model.sqrt = parse_rounding(option, value);
    } else if (option == "input") {
      if (value == "chop") model.input = InputConversion::chop;
      else if (value == "round") model.input = InputConversion::round;
      else if (value == "divide") model.input = InputConversion::divide;
      else throw ModelSpecError("input must be chop, round or divide, not " + quoted(value));
    } else if (option == "output") {
      if (value == "even") model.output = OutputRounding::half_even;
      else if (value == "up") model.output = OutputRounding::half_up;
      else throw ModelSpecError("output must be even or up, not " + quoted(value));
    } else {
      throw ModelSpecError("unknown option " + quoted(option) + " (arith, sqrt, input, output)");
    }
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return model;
}

const ArithmeticModel& current_model() { return current ? *current : default_model(); }

ModelScope::ModelScope(const ArithmeticModel& model) : previous_(current) { current = &model; }
ModelScope::~ModelScope() { current = previous_; }

}  // namespace solwave::arith
