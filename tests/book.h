#pragma once
// The literate machinery: book.md holds verbatim copies of code from the
// sources, and these functions check (or restore) that the copies match.
// Everything here works on text in memory; book_tool reads the disk.
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace mc::book {

// One thing wrong. `line` is a line of book.md, or 0 when none applies (the
// message then starts with its own location, e.g. "common/rng.h:12: ...").
struct Problem {
    int line = 0;
    std::string message;  // one line
    std::string detail;   // optional further lines, e.g. a two-line diff
};

// "book.md:LINE: message", followed by the detail lines, indented.
std::string to_string(const Problem& problem);

// --- source files -----------------------------------------------------------

// A misplaced marker: an unclosed anchor, an ANCHOR_END without its ANCHOR,
// a name used twice, a marker without a proper name.
struct MarkerError {
    int line = 0;  // of the source file
    std::string message;
};

// A source file as the book sees it. Marker lines (`// ANCHOR: name`,
// `// ANCHOR_END: name`) are dropped everywhere, and every listing is
// dedented by the common leading whitespace of its non-blank lines.
// Each listing is a sequence of lines, each ending in '\n'.
struct Source {
    std::map<std::string, std::string, std::less<>> anchors;  // name -> listing
    std::string whole;                                        // the whole file
    std::vector<MarkerError> errors;                          // by line
    std::set<std::string, std::less<>> broken;                // names with an error: no listing
};

Source parse_source(std::string_view text);

// Removes the common leading whitespace of the non-blank lines; blank lines
// become empty. `lines` end in '\n', and so does the result's every line.
std::string dedent(std::string_view lines);

// --- book.md ----------------------------------------------------------------

// `<!-- listing: path#anchor -->` and the fenced block on the line after it.
struct Listing {
    int line = 0;                // of the directive
    std::string target;          // "common/rng.h#pcg32", as written
    std::string path;            // "common/rng.h"
    std::string anchor;          // "pcg32"; empty for the whole file
    std::string fence;           // the opening fence line, e.g. "```cpp"
    std::size_t body_begin = 0;  // the fence's content, as offsets into the
    std::size_t body_end = 0;    // book's text: lines ending in '\n'
};

struct ChapterMarker {
    int line = 0;
    std::string folder;  // "04_importance"
};

// `![alt text](figures/ch04_disk.png)`
struct Figure {
    int line = 0;
    std::string path;  // "figures/ch04_disk.png"
};

// What book.md says, and what is malformed in it (directives without a
// fence, unterminated fences, ...). Code blocks and `code spans` are
// skipped: a directive or image inside one is an example, not a use.
struct Book {
    std::vector<Listing> listings;
    std::vector<ChapterMarker> chapters;
    std::vector<Figure> figures;
    std::vector<Problem> problems;
};

Book parse_book(std::string_view text);

// --- the project as a whole ---------------------------------------------------

// What checking needs to know about the project tree. book_tool fills it in
// from the disk; the unit tests from a map of files.
struct Project {
    std::string book;  // the text of book.md
    // A file's text by its path relative to the root; nullopt if there is none.
    std::function<std::optional<std::string>(const std::string& path)> read;
    // Whether a file exists (for images, which need not be read).
    std::function<bool(const std::string& path)> exists;
    std::vector<std::string> chapter_folders;  // folders in chapters/ holding a main.cpp
    std::vector<std::string> figure_files;     // names of the files in figures/
};

struct Report {
    std::vector<Problem> problems;
    int listings = 0;
    int chapters = 0;
    int figures = 0;  // distinct images embedded
};

// Every listing matches its source, every chapter has one section, every
// embedded image exists and every file in figures/ is embedded.
Report check_book(const Project& project);

struct Update {
    std::string book;  // the new text of book.md
    int listings = 0;
    int changed = 0;                // listings whose content was rewritten
    std::vector<Problem> problems;  // listings that could not be resolved
};

// Copies each listing's source into its fence; the rest of the text is kept
// byte for byte. Listings that cannot be resolved are left as they are.
Update update_book(const Project& project);

}  // namespace mc::book
