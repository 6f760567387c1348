// Tests of core::InputError and core::printableText (core/error.hpp): the parts of what() and
// their order, and the escaping of every byte outside printable UTF-8, checked against a UTF-8
// decoder written here from RFC 3629 (code points, not byte ranges), on hand cases and on random
// byte strings. Also through the two model readers: binary garbage in a file never reaches
// what() raw.
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <string>

#include "core/error.hpp"
#include "core/lp_format_reader.hpp"
#include "core/mps.hpp"

using namespace discern::core;

namespace {

/// Decodes one UTF-8 sequence at text[i] by shifting bits (RFC 3629, section 3); returns its
/// length, or 0 if it is not a well-formed encoding of a character that is printable: not a
/// control (U+0000..U+001F, U+007F..U+009F), not a surrogate, at most U+10FFFF, not overlong.
std::size_t decodePrintable(const std::string& text, std::size_t i) {
  const auto b = static_cast<unsigned char>(text[i]);
  int n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > text.size()) return 0;
  std::uint32_t cp = n == 1 ? b : b & (0x7F >> n);
  for (int k = 1; k < n; ++k) {
    const auto c = static_cast<unsigned char>(text[i + k]);
    if ((c >> 6) != 0x2) return 0;
    cp = (cp << 6) | (c & 0x3F);
  }
  const std::uint32_t smallest[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < smallest[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  if (cp < 0x20 || (cp >= 0x7F && cp <= 0x9F)) return 0;
  return static_cast<std::size_t>(n);
}

/// True if `text` is printable UTF-8 through and through.
bool isPrintableUtf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = decodePrintable(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

/// Undoes printableText on a text without backslashes of its own.
std::string unescape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\') {
      REQUIRE(i + 3 < text.size());
      REQUIRE(text[i + 1] == 'x');
      out += static_cast<char>(std::stoi(text.substr(i + 2, 2), nullptr, 16));
      i += 3;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

TEST_CASE("InputError: file, line, column and field lead the message", "[error]") {
  const InputError e("m.lp", 12, 7, "objective", "bad number '3.0.1'");
  CHECK(std::string(e.what()) == "m.lp:12:7: field 'objective': bad number '3.0.1'");
  CHECK(e.file() == "m.lp");
  CHECK(e.line() == 12);
  CHECK(e.column() == 7);
  CHECK(e.field() == "objective");
  CHECK(e.message() == "bad number '3.0.1'");
  CHECK(std::string(InputError("m.mps", 3, "row", "x").what()) == "m.mps:3: field 'row': x");
  CHECK(std::string(InputError("m.mps", 0, "file", "x").what()) == "m.mps: field 'file': x");
  CHECK(std::string(InputError("m.mps", 0, 4, "", "x").what()) == "m.mps: x");  // no line
  CHECK(std::string(InputError("plain").what()) == "plain");
}

TEST_CASE("printableText escapes exactly the bytes outside printable UTF-8", "[error]") {
  CHECK(printableText("row 'c1' <= 4") == "row 'c1' <= 4");
  CHECK(printableText("gr\xc3\xb6\xc3\x9f" "e \xe2\x82\xac \xf0\x9f\x99\x82") ==
        "gr\xc3\xb6\xc3\x9f" "e \xe2\x82\xac \xf0\x9f\x99\x82");  // ö ß € and an emoji stay
  CHECK(printableText(std::string("a\0b", 3)) == "a\\x00b");
  CHECK(printableText("tab\there\nnew\x7f") == "tab\\x09here\\x0anew\\x7f");
  CHECK(printableText("\xff\xfe") == "\\xff\\xfe");
  CHECK(printableText("\xc2\x85") == "\\xc2\\x85");          // U+0085, a C1 control
  CHECK(printableText("\xc0\xaf") == "\\xc0\\xaf");          // overlong '/'
  CHECK(printableText("\xe0\x80\xaf") == "\\xe0\\x80\\xaf");  // overlong, three bytes
  CHECK(printableText("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // surrogate U+D800
  CHECK(printableText("\xf4\x90\x80\x80") == "\\xf4\\x90\\x80\\x80");  // above U+10FFFF
  CHECK(printableText("x\xe2\x82") == "x\\xe2\\x82");       // cut short at the end
  CHECK(printableText("\xe2\x82x") == "\\xe2\\x82x");       // cut short by an ASCII byte
  CHECK(printableText("\x80 ok") == "\\x80 ok");            // a lone continuation byte
}

TEST_CASE("printableText on random bytes: printable output, and nothing lost", "[error]") {
  std::mt19937 gen(7);
  // Bytes biased towards UTF-8 lead and continuation bytes, so that valid sequences occur.
  const std::string pool =
      "aZ9 '\t\n\x01\x7f\x80\x85\xa0\xbf\xc2\xc3\xdf\xe0\xe2\xed\xef\xf0\xf4\xf5\xff";
  for (int round = 0; round < 3000; ++round) {
    std::string text;
    const int length = static_cast<int>(gen() % 12);
    for (int k = 0; k < length; ++k) text += pool[gen() % pool.size()];
    const std::string shown = printableText(text);
    INFO(shown);
    CHECK(isPrintableUtf8(shown));
    CHECK(unescape(shown) == text);
    if (isPrintableUtf8(text)) CHECK(shown == text);  // printable text is left alone
  }
}

TEST_CASE("binary garbage in a model file is escaped in the reader's message", "[error]") {
  const std::string garbage = "\xff\x01\x9b[31m";  // not UTF-8, a control, an ANSI escape
  const std::string mps =
      "NAME t\nROWS\n N obj\n L c\nCOLUMNS\n x obj 1 c" + garbage + " 1\nENDATA\n";
  const std::string lp = "Minimize\n obj: x + y" + garbage + "\nEnd\n";
  for (int which = 0; which < 2; ++which) {
    try {
      which == 0 ? readMpsString(mps, "g.mps") : readLpString(lp, "g.lp");
      FAIL("no error");
    } catch (const InputError& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(isPrintableUtf8(what));
      CHECK(what.find("\\xff\\x01\\x9b[31m") != std::string::npos);
    }
  }
}
