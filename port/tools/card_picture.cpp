#include "tools/card_picture.hpp"

#include <fmt/format.h>

#include <limits>
#include <sstream>

#include "deck/deck_cards.hpp"
#include "deck/deck_walk.hpp"
#include "fortran_io/card_reader.hpp"
#include "fortran_io/deck_error.hpp"

namespace solwave::cards {

namespace {

// Collects each card of the range, each READ and each field as the walk of
// the deck reads them, as check's listing does.
class FieldCollector : public fio::ReadObserver, public core::DeckVisitor<float> {
 public:
  FieldCollector(std::vector<PictureCard>& cards, Keypunch keypunch, const std::string& deck,
                 CardRange range)
      : cards_(cards), keypunch_(keypunch), deck_(deck), range_(range) {}
  void statement(std::string_view label, std::string_view format) override {
    statement_ = fmt::format("READ {} {}", label, format);
  }
  void card(int number, const std::string& text) override {
    PictureCard picture;
    picture.number = number;
    picture.punches = punch_card(keypunch_, text, deck_, number);
    drawn_ = number >= range_.from && number <= range_.to;
    if (!drawn_) return;
    picture.text = text.substr(0, kColumns);
    picture.text.resize(kColumns, ' ');
    picture.statement = after_walk_ ? std::string() : statement_;
    cards_.push_back(std::move(picture));
  }
  void field(const fio::FieldRead& read) override {
    if (!drawn_ || cards_.empty() || cards_.back().number != read.where.card) return;
    PictureField field;
    field.first_column = read.where.first_column;
    field.last_column = read.where.last_column;
    field.variable = read.where.variable;
    field.descriptor = read.edit.descriptor;
    field.width = read.edit.width;
    field.digits = read.edit.digits;
    field.implied_point = read.edit.descriptor == 'F' && read.edit.digits > 0 &&
                          read.where.text.find('.') == std::string::npos &&
                          read.where.text.find_first_of("123456789") != std::string::npos;
    cards_.back().fields.push_back(field);
  }
  void run(const core::ConstantsCard<float>&, const core::StringCard&,
           const core::TimestepCard<float>&, const core::VelocityCard&,
           const std::vector<float>&) override {}
  void end_walk() { after_walk_ = true; }

 private:
  std::vector<PictureCard>& cards_;
  Keypunch keypunch_;
  const std::string& deck_;
  CardRange range_;
  std::string statement_;
  bool after_walk_ = false, drawn_ = false;
};

// Clears the reader's observer however the picture ends.
struct Observing {
  Observing(fio::CardReader& reader, fio::ReadObserver* observer) : reader(reader) {
    reader.set_observer(observer);
  }
  ~Observing() { reader.set_observer(nullptr); }
  fio::CardReader& reader;
};

std::string escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

DeckPicture picture_cards(fio::CardReader& reader, Keypunch keypunch, CardRange range) {
  DeckPicture picture;
  FieldCollector collector(picture.cards, keypunch, reader.deck_name(), range);
  Observing observing(reader, &collector);
  core::DeckCards<float> deck_cards(reader);
  bool stopped = false;
  try {
    core::walk_deck(deck_cards, collector);
    stopped = true;
  } catch (const fio::DeckError& error) {
    // A card that cannot be decoded ends the deck here, as it ends a run;
    // after a bad field (or at the end of the deck) the picture still shows
    // every card.
    if (error.card() > reader.cards_read() && !tools::ends_the_deck(error.message())) throw;
  }
  collector.end_walk();
  if (stopped) {
    picture.unread = tools::read_unread_cards(reader);
  } else {
    // Nothing is warned of past a bad field: the range is all it needs.
    while (reader.cards_read() < range.to && reader.next_card()) {
    }
    picture.whole_deck = reader.cards_read() < range.to;
  }
  picture.cards_read = reader.cards_read();
  return picture;
}

std::vector<PictureCard> picture_cards(const std::string& deck_text, const std::string& deck,
                                       Keypunch keypunch, fio::BlankMode blank) {
  std::istringstream in(deck_text);
  fio::CardReader reader(in, deck, blank);
  const int all = std::numeric_limits<int>::max();
  return picture_cards(reader, keypunch, CardRange{1, all}).cards;
}

void write_cards_svg(const std::vector<PictureCard>& cards, const std::string& title,
                     const std::string& count, Keypunch keypunch,
                     const std::function<void(std::string_view)>& write) {
  using G = CardGeometry;
  const double left = 10;
  const double panel = G::panel_top + G::height + G::panel_gap;
  const double total_height = 30 + panel * static_cast<double>(cards.size());
  write(
      fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.1f}\" height=\"{:.1f}\" "
                  "viewBox=\"0 0 {:.1f} {:.1f}\" font-family=\"monospace\">\n"
                  "<title>{}</title>\n<text x=\"{}\" y=\"20\" font-size=\"12\">{} ({}, {} keypunch "
                  "codes)</text>\n",
                  G::width + 2 * left, total_height, G::width + 2 * left, total_height,
                  escape(title), left, escape(title), escape(count),
                  escape(keypunch_name(keypunch))));
  std::string svg;
  auto column_x = [](int column) { return G::first_column_x + G::column_pitch * (column - 1); };
  for (std::size_t index = 0; index < cards.size(); ++index) {
    const PictureCard& card = cards[index];
    const double top = 30 + panel * static_cast<double>(index) + G::panel_top;
    svg += fmt::format("<g class=\"card\" data-card=\"{}\" transform=\"translate({},{:.1f})\">\n",
                       card.number, left, top);
    // The 5081's outline, its top left corner cut off.
    svg += fmt::format(
        "<path class=\"card-outline\" d=\"M 18 0 L {w} 0 L {w} {h} L 0 {h} L 0 30 Z\" "
        "fill=\"#f5ecd0\" stroke=\"#8a7a50\"/>\n",
        fmt::arg("w", G::width), fmt::arg("h", G::height));
    svg += fmt::format("<text x=\"0\" y=\"-26\" font-size=\"9\">card {}{}{}</text>\n", card.number,
                       card.statement.empty() ? "" : ": ",
                       card.statement.empty() ? "read by no READ" : escape(card.statement));
    // The fields of the FORMAT that read the card.
    for (const PictureField& field : card.fields) {
      const double x0 = column_x(field.first_column) - G::column_pitch / 2 + 0.5;
      const double x1 = column_x(field.last_column) + G::column_pitch / 2 - 0.5;
      svg += fmt::format(
          "<path class=\"field\" d=\"M {:.2f} -4 L {:.2f} -8 L {:.2f} -8 L {:.2f} -4\" "
          "fill=\"none\" stroke=\"#205090\"/>\n"
          "<text x=\"{:.2f}\" y=\"-11\" font-size=\"5.5\" fill=\"#205090\">{} {}{}{}</text>\n",
          x0, x0, x1, x1, x0, escape(field.variable), field.descriptor, field.width,
          field.descriptor == 'F' ? fmt::format(".{}", field.digits) : std::string());
      if (field.implied_point) {
        // The implied point: d digits from the field's right end.
        const double x = column_x(field.last_column - field.digits) + G::column_pitch / 2;
        svg += fmt::format(
            "<path class=\"implied-point\" d=\"M {:.2f} 1 L {:.2f} 5 L {:.2f} 1 Z\" "
            "fill=\"#c02020\"/>\n",
            x - 2, x, x + 2);
      }
    }
    // The interpreted characters along the top edge.
    for (int column = 1; column <= kColumns; ++column) {
      const char c = card.text[static_cast<std::size_t>(column) - 1];
      if (c == ' ') continue;
      svg += fmt::format(
          "<text class=\"interpreted\" x=\"{:.2f}\" y=\"11\" font-size=\"8\" "
          "text-anchor=\"middle\">{}</text>\n",
          column_x(column), escape(std::string(1, c)));
    }
    // The printed digits of rows 0 to 9 and the column numbers.
    for (int r = 2; r < kRows; ++r) {
      const double y = G::first_row_y + G::row_pitch * r;
      std::string digits;
      for (int column = 1; column <= kColumns; ++column)
        digits += fmt::format("<tspan x=\"{:.2f}\">{}</tspan>", column_x(column), kRowNames[r]);
      svg += fmt::format(
          "<text class=\"row-digits\" y=\"{:.1f}\" font-size=\"6\" "
          "text-anchor=\"middle\" fill=\"#a08850\">{}</text>\n",
          y + 2, digits);
    }
    for (double y :
         {G::first_row_y + G::row_pitch * 2 + 9, G::first_row_y + G::row_pitch * 11 + 11}) {
      std::string numbers;
      for (int column = 1; column <= kColumns; ++column)
        numbers += fmt::format("<tspan x=\"{:.2f}\">{}</tspan>", column_x(column), column);
      svg += fmt::format(
          "<text class=\"column-numbers\" y=\"{:.1f}\" font-size=\"3\" "
          "text-anchor=\"middle\" fill=\"#a08850\">{}</text>\n",
          y, numbers);
    }
    // The holes.
    for (int column = 1; column <= kColumns; ++column)
      for (int r = 0; r < kRows; ++r) {
        if (!(card.punches[static_cast<std::size_t>(column) - 1] & row_bit(kRowNames[r]))) continue;
        svg += fmt::format(
            "<rect class=\"hole\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{}\" height=\"{}\" "
            "fill=\"#202020\"/>\n",
            column_x(column) - G::hole_width / 2,
            G::first_row_y + G::row_pitch * r - G::hole_height / 2, G::hole_width, G::hole_height);
      }
    svg += "</g>\n";
    write(svg);
    svg.clear();
  }
  write("</svg>\n");
}

std::string render_cards_svg(const std::vector<PictureCard>& cards, const std::string& title,
                             Keypunch keypunch) {
  std::string svg;
  write_cards_svg(cards, title,
                  cards.size() == 1 ? std::string("1 card") : fmt::format("{} cards", cards.size()),
                  keypunch, [&svg](std::string_view bytes) { svg += bytes; });
  return svg;
}

}  // namespace solwave::cards
