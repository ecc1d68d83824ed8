// `solwave cards convert|show`: a deck from one card medium to another, and
// a picture of the deck as punched cards (cards/card_media.hpp,
// tools/card_picture.hpp).
//
//   solwave cards convert [--cards F] [--keypunch K] --to F [--to-keypunch K] [-o FILE] [DECK]
//   solwave cards show [--cards F] [--keypunch K] [--blank null|zero] [--cards-from N]
//                      [--cards-to N] [-o FILE.svg] [DECK]
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cards/card_media.hpp"
#include "tools/card_picture.hpp"
#include "cli/card_media_options.hpp"
#include "cli/choice.hpp"
#include "cli/command_options.hpp"
#include "cli/commands.hpp"
#include "command_io/deck_input.hpp"
#include "command_io/diagnostics.hpp"
#include "command_io/output_file.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/card_reader.hpp"
#include "tools/card_picture.hpp"
#include "tools/unread_cards.hpp"

namespace solwave::cli {

using command_io::DeckInput;
using command_io::DeckOpenError;
using command_io::DeckReadError;
using command_io::diagnose;
using command_io::exit_status;
using command_io::OutputFile;
using command_io::OutputFileError;

namespace {

struct CardsOptions {
  std::string deck = "-";
  std::string output = "-";
  cards::Format to = cards::Format::text;
  std::optional<cards::Keypunch> to_keypunch;
  fio::BlankMode blank = fio::BlankMode::null;
  cards::CardRange range;
  bool range_to_given = false;
  bool svg = true;
};

// The output file or standard output (output_file.hpp: never one of the
// inputs, an existing file kept when nothing is written), its errors
// reported once.
class Output {
 public:
  Output(const std::string& path, const std::string& input, const std::string& what,
         command_io::Records records = command_io::Records::lines) {
    try {
      file_.emplace(path, std::vector<std::string>{input}, what, records);
    } catch (const OutputFileError& error) {
      where_ = error.where();
      error_ = error.what();
    }
  }
  bool ok() const { return error_.empty() && file_ && file_->error() == 0; }
  // bytes end a record: a card on its medium (160 bytes of column binary
  // hold no line end), or the picture whole.
  void write(std::string_view bytes) {
    if (ok()) file_->write_record(bytes);
  }
  // Closes the file; complete false: the command failed, and a file nothing
  // was written to is left as it was. 0, or 2 after a message.
  int finish(bool complete = true) {
    if (error_.empty()) {
      try {
        file_->close(complete);
      } catch (const OutputFileError& error) {
        where_ = error.where();
        error_ = error.what();
      }
    }
    if (error_.empty()) return 0;
    diagnose("{}: error: {}", where_, error_);
    return 2;
  }

 private:
  std::optional<OutputFile> file_;
  std::string where_, error_;
};

// Opens the deck, calls each(card, number) for each text card; 0, or 2
// after a message.
template <class Each>
int for_each_card(const std::string& path, fio::BlankMode blank, Each&& each) {
  const std::string name = command_io::input_name(path);
  try {
    DeckInput deck(path);
    fio::CardReader reader(card_media_stream(deck), deck.name(), blank);
    while (std::optional<std::string> card = reader.next_card())
      if (!each(*card, reader.cards_read(), deck.name())) return 2;
    return 0;
  } catch (const DeckOpenError& error) {
    diagnose("{}:0:0: error: {}", name, error.what());
  } catch (const DeckReadError& error) {
    diagnose("{}: error: cannot read the deck: {}", name, error.what());
  } catch (const fio::DeckError& error) {
    diagnose("{}", error.what());
  }
  return 2;
}

int convert_command(const CardsOptions& options) {
  Output out(options.output, options.deck, "the deck");
  if (!out.ok()) return out.finish(false);
  const cards::Keypunch keypunch = options.to_keypunch.value_or(card_media_choice().keypunch);
  const int status =
      for_each_card(options.deck, fio::BlankMode::null,
                    [&](const std::string& card, int number, const std::string& name) {
                      out.write(cards::encode_card(options.to, keypunch, card, name, number));
                      return out.ok();
                    });
  const int written = out.finish(status == 0);
  return status != 0 ? status : written;
}

int show_command(const CardsOptions& options) {
  // Refused before the deck is read when it is the deck itself.
  Output out(options.output, options.deck, "the picture", command_io::Records::document);
  if (!out.ok()) return out.finish(false);
  const std::string name = options.deck == "-" ? "<stdin>" : options.deck;
  const cards::Keypunch keypunch = card_media_choice().keypunch;
  try {
    DeckInput deck(options.deck);
    fio::CardReader reader(card_media_stream(deck), deck.name(), options.blank);
    const cards::DeckPicture picture = cards::picture_cards(reader, keypunch, options.range);
    for (const tools::UnreadCardWarning& warning : picture.unread)
      diagnose("{}:{}:{}: warning: {}", deck.name(), warning.card, warning.column, warning.message);
    const int from = options.range.from;
    const int drawn = static_cast<int>(picture.cards.size());
    const std::string of = picture.whole_deck
                               ? fmt::format("{}", picture.cards_read)
                               : fmt::format("a deck of more than {}", picture.cards_read);
    std::string count;
    if (drawn == picture.cards_read && picture.whole_deck)
      count = drawn == 1 ? "1 card" : fmt::format("{} cards", drawn);
    else if (drawn == 0)
      count = fmt::format("no card drawn: card {} is past the deck's {}", from, of);
    else
      count = fmt::format("cards {}-{} of {} drawn; --cards-from and --cards-to draw others", from,
                          from + drawn - 1, of);
    cards::write_cards_svg(picture.cards, deck.name(), count, keypunch,
                           [&out](std::string_view bytes) { out.write(bytes); });
    return out.finish();
  } catch (const DeckOpenError& error) {
    out.finish(false);
    diagnose("{}:0:0: error: {}", name, error.what());
  } catch (const DeckReadError& error) {
    out.finish(false);
    diagnose("{}: error: cannot read the deck: {}", name, error.what());
  } catch (const fio::DeckError& error) {
    out.finish(false);
    diagnose("{}", explain_card_error(error));
  }
  return 2;
}

}  // namespace

void add_cards_command(CLI::App& app, int& status) {
  auto options = std::make_shared<CardsOptions>();
  CLI::App* cards =
      app.add_subcommand("cards",
                         "card media: convert a deck between text, card images, EBCDIC and SIMH's "
                         "formats, or draw it as punched cards");
  cards->require_subcommand(1);

  CLI::App* convert = cards->add_subcommand(
      "convert", "write the deck on another medium (for SIMH, Hercules or a card punch)");
  convert->add_option("DECK", options->deck, "the deck; - or absent: standard input");
  add_output_option(*convert, options->output, "the deck", " (never the deck read)");
  add_card_media_options(*convert);
  add_choice<cards::Format>(*convert, "--to", options->to,
                            {{"text", cards::Format::text},
                             {"image", cards::Format::image},
                             {"ebcdic", cards::Format::ebcdic},
                             {"column-binary", cards::Format::column_binary},
                             {"simh-cbn", cards::Format::simh_cbn},
                             {"simh-bcd", cards::Format::simh_bcd}},
                            "the medium to write (default text)");
  std::vector<std::pair<std::string, cards::Keypunch>> keypunches;
  for (cards::Keypunch keypunch : cards::kKeypunches)
    keypunches.emplace_back(cards::keypunch_option(keypunch), keypunch);
  convert
      ->add_option_function<std::string>(
          "--to-keypunch",
          [options, keypunches](const std::string& text) {
            for (const auto& [key, value] : keypunches)
              if (key == text) options->to_keypunch = value;
          },
          "the keypunch to punch with (default: --keypunch's)")
      ->check(CLI::IsMember({"029", "026-fortran", "026-commercial"}))
      ->option_text("029|026-fortran|026-commercial");
  convert->callback([options, &status] { status = exit_status(convert_command(*options)); });

  CLI::App* show = cards->add_subcommand(
      "show",
      "draw the deck as punched IBM 5081 cards (SVG), with the fields that each READ "
      "takes from each card");
  show->add_option("DECK", options->deck, "the deck; - or absent: standard input");
  add_output_option(*show, options->output, "the SVG", " (never the deck read)", "FILE.svg");
  add_card_media_options(*show);
  add_choice<fio::BlankMode>(*show, "--blank", options->blank,
                             {{"null", fio::BlankMode::null}, {"zero", fio::BlankMode::zero}},
                             "read the fields as run --blank would (default null)");
  show->add_option("--cards-from", options->range.from,
                   fmt::format("the first card to draw (default 1); at most {} are drawn",
                               cards::kMaxCardsDrawn))
      ->option_text("N")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  show->add_option("--cards-to", options->range.to,
                   fmt::format("the last card to draw (default: the {}th from --cards-from)",
                               cards::kMaxCardsDrawn))
      ->option_text("N")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->each([options](const std::string&) { options->range_to_given = true; });
  add_choice<bool>(*show, "--format", options->svg, {{"svg", true}},
                   "the picture's format: SVG, the only one (open it in a browser)");
  show->callback([options, &status] {
    // The picture is SVG: a file named for a raster or PDF would not open.
    const std::string& output = options->output;
    const std::size_t dot = output.rfind('.');
    if (output != "-" && dot != std::string::npos && output.find('/', dot) == std::string::npos) {
      std::string extension = output.substr(dot + 1);
      for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (extension == "png" || extension == "pdf" || extension == "jpg" || extension == "jpeg") {
        diagnose("{}: error: not written: cards show draws SVG only; name the file .svg",
                 fio::printable(output));
        status = exit_status(2);
        return;
      }
    }
    cards::CardRange& range = options->range;
    if (!options->range_to_given)
      range.to = range.from +
                 std::min(cards::kMaxCardsDrawn - 1, std::numeric_limits<int>::max() - range.from);
    if (range.to < range.from || range.to - range.from >= cards::kMaxCardsDrawn) {
      diagnose(
          "error: --cards-from {} --cards-to {}: a picture draws 1 to {} cards, so that a "
          "browser can open it",
          range.from, range.to, cards::kMaxCardsDrawn);
      status = exit_status(2);
      return;
    }
    status = exit_status(show_command(*options));
  });
}

}  // namespace solwave::cli
