// The CSV reader of `ominus eval` (verify/io/csv_reader.hpp) on bad input: random
// byte strings, and valid files with random corruptions.  It must never crash,
// account for every line (a record, a bad line with its number and reason, or
// blank), read every line left intact exactly as written, and reject every
// corruption that makes a line invalid.  A line's number is where it is in
// the text the reader was given: corruptions that insert or delete a line end
// move the lines after them.  Plus one example per kind of bad input, through
// `ominus eval`.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "io/csv.hpp"
#include "io/csv_reader.hpp"
#include "io/eval.hpp"

namespace ominus::csv {
namespace {

const std::vector<std::string> kPoseColumns = {"x", "y", "z", "psi", "theta", "phi"};
// Small, so that the property reaches it; valid lines stay below 500 bytes
// (six numbers of at most 28 bytes, seven commas, two notes of at most
// kNoteLength characters of at most 4 bytes, a CR).
constexpr std::size_t kTestMaxLine = 512;
constexpr int kNoteLength = 40;

struct Outcome {
  bool is_record;
  Record record;  // passthrough copied below: the reader's views do not last
  std::vector<std::string> passthrough;
  std::string reason;
};

struct ReadResult {
  bool header_ok = false;
  Problem header_problem;
  std::map<long, Outcome> by_line;
  bool line_numbers_increase = true;
};

ReadResult read_all(const std::string& text, std::size_t max_line = kTestMaxLine) {
  std::istringstream in(text);
  Reader reader(in, kPoseColumns, max_line);
  ReadResult result;
  result.header_ok = reader.read_header(result.header_problem);
  if (!result.header_ok) return result;
  Record record;
  Problem problem;
  long last = 0;
  for (Reader::Outcome o; (o = reader.next(record, problem)) != Reader::Outcome::end;) {
    const bool is_record = o == Reader::Outcome::record;
    const long line = is_record ? record.line_number : problem.line_number;
    result.line_numbers_increase = result.line_numbers_increase && line > last;
    last = line;
    Outcome& out = result.by_line[line];
    out.is_record = is_record;
    if (is_record) {
      out.record = record;
      out.passthrough.assign(record.passthrough.begin(), record.passthrough.end());
    } else {
      out.reason = problem.reason;
    }
  }
  return result;
}

// A reason is short, printable, and names something.
bool is_clear(const std::string& reason) {
  std::string why;
  return !reason.empty() && reason.size() < 200 && find_unreadable_byte(reason, why) == std::string::npos;
}

bool same_number(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) && std::signbit(a) == std::signbit(b);
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// The lines of `text` as the reader numbers them (line 1 first): split at
// every '\n' and nowhere else, without it; a last line without one counts.
std::vector<std::string> physical_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

// The reader skips a line silently when it is blank and not too long.
bool is_skipped(const std::string& line, std::size_t max_line) { return line.size() <= max_line && is_blank(line); }

// ---- a valid file ----

rc::Gen<double> any_value() {
  using limits = std::numeric_limits<double>;
  return rc::gen::weightedOneOf<double>({
      {6, rc::gen::arbitrary<double>()},
      {1, rc::gen::element(0.0, -0.0, limits::denorm_min(), -limits::min() / 3, limits::max(), -limits::max())},
      {1, rc::gen::element(limits::infinity(), -limits::infinity(), limits::quiet_NaN(), -limits::quiet_NaN())},
  });
}

// The text of v in one of the forms the dialect accepts, padded with blanks.
std::string number_text(double v, int form, const std::string& left, const std::string& right) {
  std::string text;
  if (form == 0 || !std::isfinite(v)) {
    append_number(text, v);  // 17 significant digits
  } else if (form == 1) {
    char buffer[64];
    text.assign(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);  // shortest
  } else {
    char buffer[64];
    text = std::signbit(v) ? "-0x" : (form == 2 ? "0x" : "+0x");
    text.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, std::abs(v), std::chars_format::hex).ptr);
  }
  return left + text + right;
}

rc::Gen<std::string> blanks() { return rc::gen::container<std::string>(rc::gen::element(' ', '\t')); }

// Printable text without commas, some of it beyond ASCII; no blanks at the
// ends (split trims them).
rc::Gen<std::string> passthrough_text() {
  return rc::gen::map(
      rc::gen::withSize([](int size) {
        return rc::gen::resize(
            std::min(size, kNoteLength),
            rc::gen::container<std::vector<std::string>>(rc::gen::element<std::string>(
                "a", "Z", "0", "_", "-", " ", ".", "\xc3\xa9", "\xe2\x86\x92", "\xf0\x9d\x9c\x83", "\"", ";")));
      }),
      [](const std::vector<std::string>& pieces) {
        std::string s;
        for (const auto& p : pieces) s += p;
        const auto first = s.find_first_not_of(' '), last = s.find_last_not_of(' ');
        return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
      });
}

struct Line {
  std::string content, ending;
  std::vector<std::pair<std::size_t, std::size_t>> number_spans;  // [begin, end) of each pose field in content
  std::vector<std::pair<std::size_t, std::size_t>> note_spans;    // and of each other field
  std::vector<double> numbers;                                    // in kPoseColumns order
  std::vector<std::string> passthrough;
  bool blank = false;
};

struct File {
  std::vector<std::string> header;  // column names in file order
  std::vector<Line> lines;          // after the header, which is line 1

  std::string text() const {
    std::string t;
    for (std::size_t f = 0; f < header.size(); ++f) t += (f ? "," : "") + header[f];
    t += "\n";
    for (const Line& l : lines) t += l.content + l.ending;
    return t;
  }
};

File draw_file() {
  File file;
  file.header = kPoseColumns;
  const auto extra = *rc::gen::inRange(0, 3);
  for (int e = 0; e < extra; ++e)
    file.header.insert(file.header.begin() + *rc::gen::inRange<long>(0, static_cast<long>(file.header.size()) + 1),
                       "note" + std::to_string(e));
  const auto count = *rc::gen::inRange(0, 12);
  for (int i = 0; i < count; ++i) {
    Line line;
    // The last line may have no line end.
    line.ending = i + 1 < count ? *rc::gen::element<std::string>("\n", "\n", "\r\n")
                                : *rc::gen::element<std::string>("\n", "\r\n", "");
    if (*rc::gen::inRange(0, 8) == 0) {  // a blank line
      line.content = *blanks();
      line.blank = true;
      file.lines.push_back(line);
      continue;
    }
    line.numbers.resize(kPoseColumns.size());
    for (std::size_t f = 0; f < file.header.size(); ++f) {
      if (f) line.content += ',';
      const std::size_t begin = line.content.size();
      const auto pose_column = std::find(kPoseColumns.begin(), kPoseColumns.end(), file.header[f]);
      if (pose_column == kPoseColumns.end()) {
        line.passthrough.push_back(*passthrough_text());
        line.content += line.passthrough.back();
        line.note_spans.emplace_back(begin, line.content.size());
        continue;
      }
      const double v = *any_value();
      line.numbers[static_cast<std::size_t>(pose_column - kPoseColumns.begin())] = v;
      line.content +=
          number_text(v, *rc::gen::inRange(0, 4), *rc::gen::resize(2, blanks()), *rc::gen::resize(2, blanks()));
      line.number_spans.emplace_back(begin, line.content.size());
    }
    file.lines.push_back(line);
  }
  return file;
}

// ---- corruptions ----

// What the reader must make of a line: read it exactly as it was written,
// reject it, or anything that accounts for it (a corruption that may leave a
// valid line, or may make more than one line of it).
enum class Verdict { read_exactly, rejected, unknown };

struct Corruption {
  std::string name;
  Verdict verdict;
  bool joins_the_next_line = false;  // its line end deleted
};

// Corrupts one non-blank line in place; says whether the line must now be bad.
Corruption corrupt(Line& line) {
  std::string& s = line.content;
  const auto at = [&](std::size_t size) { return *rc::gen::inRange<std::size_t>(0, size); };
  switch (*rc::gen::inRange(0, line.ending.empty() ? 10 : 11)) {  // the last: deletes the line end
    case 0: {  // half of the time into a note, where nothing but the UTF-8 check rejects it
      std::size_t where = at(s.size() + 1);
      if (!line.note_spans.empty() && *rc::gen::arbitrary<bool>()) {
        const auto [begin, end] = line.note_spans[at(line.note_spans.size())];
        where = begin + at(end - begin + 1);
      }
      s.insert(where, *rc::gen::element<std::string>("\xff", "\x80", "\xc0\xaf", "\xed\xa0\x80", "\xe2\x82",
                                                     "\xf4\x90\x80\x80"));
      return {"not UTF-8", Verdict::rejected};
    }
    case 1:  // before the end of the content: a CR there is not a line end
      s.insert(at(s.size()), std::string(1, *rc::gen::element('\0', '\x01', '\x1b', '\x7f', '\r', '\v')));
      return {"control character", Verdict::rejected};
    case 2:
      s.insert(at(s.size() + 1), ",");
      return {"extra comma", Verdict::rejected};
    case 3: {
      std::vector<std::size_t> commas;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i] == ',') commas.push_back(i);
      s.erase(commas[at(commas.size())], 1);
      return {"missing comma", Verdict::rejected};
    }
    case 4: {  // 'q' is in no number's spelling
      const auto [begin, end] = line.number_spans[at(line.number_spans.size())];
      s.insert(begin + at(end - begin + 1), "q");
      return {"letter in a number", Verdict::rejected};
    }
    case 5: {  // blanks alone would be trimmed: the line is bad for its length only
      const auto [begin, end] = line.number_spans[at(line.number_spans.size())];
      s.insert(end, std::string(kTestMaxLine - s.size() + 1 + at(3 * kTestMaxLine), ' '));
      return {"too long", Verdict::rejected};
    }
    case 6:
      s.resize(at(s.size()));
      return {"truncated", Verdict::unknown};
    case 7:
      s[at(s.size())] = static_cast<char>(*rc::gen::arbitrary<unsigned char>());
      return {"byte replaced", Verdict::unknown};
    case 8:
      s.erase(at(s.size()), 1);
      return {"byte deleted", Verdict::unknown};
    case 9:  // two lines, or a blank one and the line itself
      s.insert(at(s.size() + 1), "\n");
      return {"line end inserted", Verdict::unknown};
    default:  // "\r\n" leaves its CR; the verdict depends on the next line
      line.ending.pop_back();
      return {"line end deleted", Verdict::unknown, true};
  }
}

// Where the reader must find each line of a corrupted file, and what.
struct Expectation {
  long line_number;             // where the line's content begins: corruptions add and remove line ends
  bool inside_the_line_before;  // the line end before it was deleted
  Verdict verdict;
  std::string corruption;  // its name, empty when intact
};

std::vector<Expectation> expectations(const File& file, const std::vector<std::optional<Corruption>>& corruptions) {
  std::vector<Expectation> expected;
  long line_number = 2;  // after the header
  for (std::size_t i = 0; i < file.lines.size(); ++i) {
    const Line& line = file.lines[i];
    const std::optional<Corruption>& c = corruptions[i];
    Verdict verdict = c ? c->verdict : Verdict::read_exactly;
    if (c && c->joins_the_next_line) {
      const bool is_last = i + 1 == file.lines.size();
      // The last line is still read without its line end.  A line joined
      // with an intact record has 2n-1 fields for n columns, or a CR inside.
      if (is_last)
        verdict = Verdict::read_exactly;
      else if (!corruptions[i + 1] && !file.lines[i + 1].blank)
        verdict = Verdict::rejected;
    }
    const bool inside = i > 0 && !file.lines[i - 1].ending.ends_with('\n');
    expected.push_back({line_number, inside, verdict, c ? c->name : std::string()});
    line_number += std::count(line.content.begin(), line.content.end(), '\n') +
                   std::count(line.ending.begin(), line.ending.end(), '\n');
  }
  return expected;
}

RC_GTEST_PROP(CsvReader, IntactLinesAreReadExactlyAndCorruptedOnesAreAccounted, ()) {
  File file = draw_file();
  std::vector<std::optional<Corruption>> corruptions(file.lines.size());
  for (std::size_t i = 0; i < file.lines.size(); ++i) {
    if (file.lines[i].blank || *rc::gen::inRange(0, 3) != 0) continue;
    corruptions[i] = corrupt(file.lines[i]);
    RC_TAG(corruptions[i]->name);
  }
  const std::string text = file.text();
  const ReadResult result = read_all(text);
  RC_ASSERT(result.header_ok);
  RC_ASSERT(result.line_numbers_increase);
  // Every line of the text is accounted for: one outcome for each line that
  // is not skipped, none for the others, none beyond the text.
  const std::vector<std::string> lines = physical_lines(text);
  for (const auto& [line_number, outcome] : result.by_line) {
    RC_ASSERT(line_number >= 2 && line_number <= static_cast<long>(lines.size()));
    if (!outcome.is_record) RC_ASSERT(is_clear(outcome.reason));
  }
  for (std::size_t k = 1; k < lines.size(); ++k)
    RC_ASSERT(result.by_line.contains(static_cast<long>(k) + 1) != is_skipped(lines[k], kTestMaxLine));
  // Each line of the file, where its content begins.
  const std::vector<Expectation> expected = expectations(file, corruptions);
  for (std::size_t i = 0; i < file.lines.size(); ++i) {
    const Line& line = file.lines[i];
    const Expectation& e = expected[i];
    const auto found = result.by_line.find(e.line_number);
    RC_LOG() << "line " << e.line_number << (e.corruption.empty() ? "" : " (" + e.corruption + ")") << ": "
             << (found == result.by_line.end() ? "nothing"
                 : found->second.is_record     ? "record"
                                               : found->second.reason)
             << "\n";
    // Blank lines are accounted for above; a line joined to the one before
    // it is that line's.
    if (line.blank || e.inside_the_line_before || e.verdict == Verdict::unknown) continue;
    RC_ASSERT(found != result.by_line.end());
    if (e.verdict == Verdict::rejected) {
      RC_ASSERT(!found->second.is_record);
      continue;
    }
    RC_ASSERT(found->second.is_record);
    for (std::size_t k = 0; k < kPoseColumns.size(); ++k)
      RC_ASSERT(same_number(found->second.record.numbers[k], line.numbers[k]));
    RC_ASSERT(found->second.passthrough == line.passthrough);
  }
}

// Bytes that make numbers, lines and trouble.
rc::Gen<std::string> random_bytes() {
  return rc::gen::container<std::string>(rc::gen::weightedOneOf<char>({
      {6, rc::gen::element('0', '1', '5', '9', '.', 'e', '-', '+', ',', 'x', 'p', 'n', 'a', 'i', 'f', ' ')},
      {2, rc::gen::element('\n', '\r', '\t', '\0', '\xff', '\xc3', '\xa9', '\xe2')},
      {1, rc::gen::arbitrary<char>()},
  }));
}

RC_GTEST_PROP(CsvReader, RandomBytesNeverLoseALine, ()) {
  const bool with_header = *rc::gen::arbitrary<bool>();
  const std::string text = (with_header ? "x,y,z,psi,theta,phi\n" : "") + *random_bytes();
  const ReadResult result = read_all(text, 64);
  if (!result.header_ok) {
    RC_ASSERT(is_clear(result.header_problem.reason));
    return;
  }
  RC_ASSERT(result.line_numbers_increase);
  // Every line after the header that is not blank gives exactly one outcome.
  const std::vector<std::string> lines = physical_lines(text);
  std::size_t header_index = 0;
  while (is_blank(lines[header_index])) ++header_index;
  for (std::size_t i = header_index + 1; i < lines.size(); ++i) {
    const auto found = result.by_line.find(static_cast<long>(i) + 1);
    RC_ASSERT((found == result.by_line.end()) == is_skipped(lines[i], 64));
    if (found == result.by_line.end()) continue;
    if (found->second.is_record) {
      RC_ASSERT(found->second.record.numbers.size() == kPoseColumns.size());
    } else {
      RC_ASSERT(is_clear(found->second.reason));
    }
  }
  const bool within_the_text =
      result.by_line.empty() || result.by_line.rbegin()->first <= static_cast<long>(lines.size());
  RC_ASSERT(within_the_text);  // (RC_ASSERT decomposes its expression: || would not short-circuit)
}

}  // namespace
}  // namespace ominus::csv

// One example of each kind of bad input, through `ominus eval`: the message
// names the line and the reason, and the good lines around it are written.
namespace ominus::verify {
namespace {

struct EvalRun {
  int status;
  std::string out, err;
};

EvalRun run(const std::string& input) {
  std::istringstream in(input);
  std::ostringstream out, err;
  const int status =
      eval(in, out, err, {.implementation = "reference", .operation = Operation::inverse, .jacobian = false});
  return {status, out.str(), err.str()};
}

// The bad line between two good ones.
void expect_bad_line(const std::string& bad, const std::string& reason) {
  const EvalRun r = run("x,y,z,psi,theta,phi\n1,2,3,0,0,0\n" + bad + "\n4,5,6,0,0,0\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("ominus eval: line 3: " + reason), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\n1,2,3,0,0,0,"), std::string::npos);
  EXPECT_NE(r.out.find("\n4,5,6,0,0,0,"), std::string::npos);
}

TEST(EvalBadInput, MalformedNumber) { expect_bad_line("1,2,3,0,0.1.2,0", "column 'theta': not a number: '0.1.2'"); }
TEST(EvalBadInput, NumberOutOfRange) {
  expect_bad_line("1,2,3,0,0,-1e400", "column 'phi': out of the range of double");
}
TEST(EvalBadInput, TooFewColumns) { expect_bad_line("1,2,3,0,0", "expected 6 fields, found 5"); }
TEST(EvalBadInput, TooManyColumns) { expect_bad_line("1,2,3,0,0,0,7", "expected 6 fields, found 7"); }
TEST(EvalBadInput, NotUtf8) { expect_bad_line("1,2,3,0,\xff,0", "not UTF-8 (byte 0xff) at byte 9"); }
TEST(EvalBadInput, TruncatedUtf8) { expect_bad_line("1,2,3,0,0,0\xe2\x82", "not UTF-8 (byte 0xe2) at byte 12"); }
TEST(EvalBadInput, NulByte) { expect_bad_line(std::string("1,2,\0,0,0,0", 11), "control character 0x00 at byte 5"); }
TEST(EvalBadInput, CarriageReturnInsideALine) { expect_bad_line("1,2,3\r,0,0,0", "control character 0x0d at byte 6"); }

TEST(EvalBadInput, VeryLongLine) {
  expect_bad_line("1,2,3,0,0," + std::string(csv::kMaxLineLength, '7'), "line longer than 1048576 bytes");
}

TEST(EvalBadInput, LongFieldIsShortenedInTheMessage) {
  const EvalRun r = run("x,y,z,psi,theta,phi\n1,2,3,0,0," + std::string(1000, 'q') + "\n");
  EXPECT_NE(r.err.find("not a number: 'qqqq"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("...' (1000 bytes)"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 200u);
}

TEST(EvalBadInput, LongLineBelowTheLimitIsRead) {
  const EvalRun r = run("note,x,y,z,psi,theta,phi\n" + std::string(100000, 'n') + ",1,2,3,0,0,0\n");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(EvalBadInput, CrlfLineEndsEverywhere) {
  const EvalRun r = run("x,y,z,psi,theta,phi\r\n1,2,3,0,0,0\r\n\r\n4,5,6,0,0,0\r\nbad\r\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("\n1,2,3,0,0,0,"), std::string::npos);
  EXPECT_NE(r.out.find("\n4,5,6,0,0,0,"), std::string::npos);
  EXPECT_NE(r.err.find("line 5: expected 6 fields, found 1"), std::string::npos) << r.err;
}

TEST(EvalBadInput, ByteOrderMarkBeforeTheHeaderIsIgnored) {
  EXPECT_EQ(run("\xef\xbb\xbfx,y,z,psi,theta,phi\n1,2,3,0,0,0\n").status, 0);
}

TEST(EvalBadInput, MissingHeader) {
  const EvalRun r = run("1,2,3,0,0,0\n4,5,6,0,0,0\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 1: no header: the first line holds numbers"), std::string::npos) << r.err;
}

TEST(EvalBadInput, HeaderMissingAColumn) {
  const EvalRun r = run("\nx,y,z,psi,phi\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 2: bad header: missing column 'theta'"), std::string::npos) << r.err;
}

TEST(EvalBadInput, HeaderNotUtf8) {
  const EvalRun r = run("x,y,z,psi,theta,phi\xff\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 1: bad header: not UTF-8 (byte 0xff) at byte 20"), std::string::npos) << r.err;
}

TEST(EvalBadInput, EmptyInput) {
  for (const char* empty : {"", "\n", " \r\n\t\n"}) {
    const EvalRun r = run(empty);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("ominus eval: empty input"), std::string::npos) << r.err;
  }
}

TEST(EvalBadInput, LastLineWithoutLineEndIsRead) {
  const EvalRun r = run("x,y,z,psi,theta,phi\n1,2,3,0,0,0");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("\n1,2,3,0,0,0,"), std::string::npos);
}

}  // namespace
}  // namespace ominus::verify
