// `solwave cards convert|show`: a deck from one card medium to another, and
// a picture of the deck as punched cards (cards/card_media.hpp,
// cards/card_picture.hpp).
//
//   solwave cards convert [--cards F] [--keypunch K] --to F [--to-keypunch K] [-o FILE] [DECK]
//   solwave cards show [--cards F] [--keypunch K] [--blank null|zero] [-o FILE.svg] [DECK]
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cards/card_media.hpp"
#include "cards/card_picture.hpp"
#include "cli/card_media_options.hpp"
#include "cli/choice.hpp"
#include "cli/command_options.hpp"
#include "cli/commands.hpp"
#include "command_io/deck_input.hpp"
#include "command_io/diagnostics.hpp"
#include "command_io/output_file.hpp"
#include "fortran_io/deck_error.hpp"
#include "fortran_io/card_reader.hpp"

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
  std::string text;
  std::string name;
  const int status = for_each_card(options.deck, options.blank,
                                   [&](const std::string& card, int, const std::string& deck) {
                                     text += card;
                                     text += '\n';
                                     name = deck;
                                     return true;
                                   });
  if (status != 0) {
    out.finish(false);
    return status;
  }
  try {
    const std::vector<cards::PictureCard> pictures =
        cards::picture_cards(text, name, card_media_choice().keypunch, options.blank);
    out.write(cards::render_cards_svg(pictures, name, card_media_choice().keypunch));
    return out.finish();
  } catch (const fio::DeckError& error) {
    out.finish(false);
    diagnose("{}", error.what());
    return 2;
  }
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
  show->callback([options, &status] { status = exit_status(show_command(*options)); });
}

}  // namespace solwave::cli
