// The book checker, on projects held in memory.
#include <doctest/doctest.h>

#include <map>
#include <string>

#include "book.h"

using mc::book::Problem;
using mc::book::Project;

namespace {

using Files = std::map<std::string, std::string>;

// A project tree from a map of path -> text, laid out as on disk.
Project project_of(const Files& files) {
    Project project;
    project.book = files.at("book.md");
    project.read = [files](const std::string& path) -> std::optional<std::string> {
        const auto found = files.find(path);
        if (found == files.end()) return std::nullopt;
        return found->second;
    };
    project.exists = [files](const std::string& path) { return files.contains(path); };
    for (const auto& [path, text] : files) {
        if (path.starts_with("chapters/") && path.ends_with("/main.cpp"))
            project.chapter_folders.push_back(path.substr(9, path.size() - 9 - 9));
        if (path.starts_with("figures/")) project.figure_files.push_back(path.substr(8));
    }
    return project;
}

const std::string sampling = R"(#pragma once
namespace mc {
// ANCHOR: radius
inline float radius(float u) {
    // ANCHOR: sqrt
    return std::sqrt(u);
    // ANCHOR_END: sqrt
}
// ANCHOR_END: radius
}
)";

const std::string book_text = R"(# Monte Carlo

<!-- chapter: 00_intro -->
## The rendering integral

The radius of a uniform sample:

<!-- listing: common/sampling.h#sqrt -->
```cpp
return std::sqrt(u);
```

![A disk of samples](figures/ch00_disk.png)

<!-- listing: common/sampling.h#radius -->
```cpp
inline float radius(float u) {
    return std::sqrt(u);
}
```
)";

Files in_sync() {
    return {{"book.md", book_text},
            {"common/sampling.h", sampling},
            {"chapters/00_intro/main.cpp", "int main() {}\n"},
            {"figures/ch00_disk.png", "PNG"}};
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

std::vector<Problem> check(const Files& files) { return mc::book::check_book(project_of(files)).problems; }

// The problems, one string each, for a readable failure message.
std::string all(const std::vector<Problem>& problems) {
    std::string text;
    for (const Problem& problem : problems) text += mc::book::to_string(problem) + "\n";
    return text;
}

bool mentions(const std::vector<Problem>& problems, const std::string& what) {
    return all(problems).find(what) != std::string::npos;
}

}  // namespace

TEST_CASE("book: anchors nest and overlap and are dedented") {
    const mc::book::Source source = mc::book::parse_source(R"(int a;
    // ANCHOR: outer
    void f() {
        // ANCHOR: inner
        int x = 1;

        // ANCHOR: overlap
        int y = 2;
        // ANCHOR_END: inner
        int z = 3;
    }
    // ANCHOR_END: outer
    // ANCHOR_END: overlap
)");
    CHECK(source.errors.empty());
    CHECK(source.anchors.at("outer") == "void f() {\n    int x = 1;\n\n    int y = 2;\n    int z = 3;\n}\n");
    CHECK(source.anchors.at("inner") == "int x = 1;\n\nint y = 2;\n");
    CHECK(source.anchors.at("overlap") == "    int y = 2;\n    int z = 3;\n}\n");
    CHECK(source.whole.find("ANCHOR") == std::string::npos);
    CHECK(source.whole.starts_with("int a;\n    void f() {\n"));
}

TEST_CASE("book: dedent keeps relative indentation and empties blank lines") {
    CHECK(mc::book::dedent("    a\n  \n      b\n") == "a\n\n  b\n");
    CHECK(mc::book::dedent("\tx\n\t\ty\n") == "x\n\ty\n");
    CHECK(mc::book::dedent("  \n") == "\n");
    CHECK(mc::book::dedent("no newline") == "no newline\n");
}

TEST_CASE("book: a book in sync has no problems") {
    const mc::book::Report report = mc::book::check_book(project_of(in_sync()));
    CHECK_MESSAGE(report.problems.empty(), all(report.problems));
    CHECK(report.listings == 2);
    CHECK(report.chapters == 1);
    CHECK(report.figures == 1);
}

TEST_CASE("book: a whole file listing drops the markers") {
    Files files = in_sync();
    files["common/small.h"] = "// ANCHOR: all\nint one = 1;\n// ANCHOR_END: all\n";
    files["book.md"] += "\n<!-- listing: common/small.h -->\n```cpp\nint one = 1;\n```\n";
    CHECK_MESSAGE(check(files).empty(), all(check(files)));
}

TEST_CASE("book: an edited listing is reported with both versions") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "return std::sqrt(u);\n```\n\n!", "return u;\n```\n\n!");
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].line == 8);
    CHECK(problems[0].message.find("common/sampling.h#sqrt") != std::string::npos);
    CHECK(problems[0].message.find("book.md:10") != std::string::npos);
    CHECK(problems[0].detail == "- book:   return u;\n+ source: return std::sqrt(u);");
    CHECK(mc::book::to_string(problems[0]).starts_with("book.md:8: listing `common/sampling.h#sqrt`"));
}

TEST_CASE("book: a listing that lost a line is reported") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "    return std::sqrt(u);\n}\n", "    return std::sqrt(u);\n");
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].detail == "- book:   <end of listing>\n+ source: }");
}

TEST_CASE("book: a missing anchor is reported") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "#sqrt", "#cube-root");
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].line == 8);
    CHECK(problems[0].message.find("has no anchor `cube-root`") != std::string::npos);
}

TEST_CASE("book: a missing file is reported") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "common/sampling.h#sqrt", "common/nowhere.h#sqrt");
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].message.find("there is no file common/nowhere.h") != std::string::npos);
}

TEST_CASE("book: a directive without a fence is reported") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "#sqrt -->\n```cpp", "#sqrt -->\n\n```cpp");
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].line == 8);
    CHECK(problems[0].message.find("not followed directly by a fenced code block") != std::string::npos);
}

TEST_CASE("book: an unterminated fence is reported") {
    Files files = in_sync();
    files["book.md"] += "<!-- listing: common/sampling.h#sqrt -->\n```cpp\nreturn std::sqrt(u);\n";
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].message.find("never closed") != std::string::npos);
}

TEST_CASE("book: a duplicate anchor is an error") {
    const mc::book::Source source =
        mc::book::parse_source("// ANCHOR: a\nx\n// ANCHOR_END: a\n// ANCHOR: a\ny\n// ANCHOR_END: a\n");
    REQUIRE(source.errors.size() == 1);
    CHECK(source.errors[0].line == 4);
    CHECK(source.errors[0].message == "anchor a is defined twice (first at line 1)");
    CHECK_FALSE(source.anchors.contains("a"));

    // In a project it is reported once, at the source line.
    Files files = in_sync();
    files["common/sampling.h"] += "// ANCHOR: sqrt\n// ANCHOR_END: sqrt\n";
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(mc::book::to_string(problems[0]) ==
          "common/sampling.h:11: anchor sqrt is defined twice (first at line 5)");
}

TEST_CASE("book: an unclosed anchor is an error") {
    const mc::book::Source source =
        mc::book::parse_source("a\n// ANCHOR: open\nb\n// ANCHOR: shut\n// ANCHOR_END: shut\n");
    REQUIRE(source.errors.size() == 1);
    CHECK(source.errors[0].line == 2);
    CHECK(source.errors[0].message.find("open is never closed") != std::string::npos);
    CHECK(source.anchors.at("shut") == "");
    CHECK(source.broken.contains("open"));
}

TEST_CASE("book: an ANCHOR_END without its ANCHOR is an error") {
    const mc::book::Source source = mc::book::parse_source("a\n// ANCHOR_END: stray\n");
    REQUIRE(source.errors.size() == 1);
    CHECK(source.errors[0].line == 2);
    CHECK(source.errors[0].message == "ANCHOR_END: stray has no ANCHOR: stray before it");
}

TEST_CASE("book: update fixes a drifted listing and keeps the rest byte-identical") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "    return std::sqrt(u);\n}\n", "    return u;  // edited\n}\n");
    files["book.md"] = replaced(files["book.md"], "```cpp\nreturn", "```c++ title=\"x\"\nreturn");
    const std::string fixed = replaced(book_text, "```cpp\nreturn", "```c++ title=\"x\"\nreturn");
    REQUIRE_FALSE(check(files).empty());

    const mc::book::Update update = mc::book::update_book(project_of(files));
    CHECK(update.problems.empty());
    CHECK(update.listings == 2);
    CHECK(update.changed == 1);
    CHECK(update.book == fixed);
    files["book.md"] = update.book;
    CHECK_MESSAGE(check(files).empty(), all(check(files)));
    CHECK(mc::book::update_book(project_of(files)).changed == 0);
}

TEST_CASE("book: update reports what it cannot resolve and fixes the rest") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "#sqrt", "#gone");
    files["book.md"] = replaced(files["book.md"], "    return std::sqrt(u);\n}\n", "}\n");
    const mc::book::Update update = mc::book::update_book(project_of(files));
    REQUIRE(update.problems.size() == 1);
    CHECK(update.problems[0].message.find("has no anchor `gone`") != std::string::npos);
    CHECK(update.changed == 1);
    CHECK(update.book == replaced(book_text, "#sqrt", "#gone"));
}

TEST_CASE("book: a chapter folder without a section is reported") {
    Files files = in_sync();
    files["chapters/01_variance/main.cpp"] = "int main() {}\n";
    files["chapters/02_notes/README"] = "no main.cpp: not a chapter\n";
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].line == 0);
    CHECK(problems[0].message.starts_with("chapters/01_variance/ has no section in book.md"));
}

TEST_CASE("book: a chapter marker without a folder is reported") {
    Files files = in_sync();
    files["book.md"] += "\n<!-- chapter: 07_missing -->\n## Missing\n";
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].line == 22);
    CHECK(problems[0].message.find("07_missing has no folder chapters/07_missing/") != std::string::npos);
}

TEST_CASE("book: a second section for a chapter is reported") {
    Files files = in_sync();
    files["book.md"] += "\n<!-- chapter: 00_intro -->\n## Again\n";
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].message.find("second section") != std::string::npos);
}

TEST_CASE("book: a chapter marker must come directly before a heading") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "00_intro -->\n", "00_intro -->\n\n");
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].line == 3);
}

TEST_CASE("book: an embedded figure that is missing is reported") {
    Files files = in_sync();
    files["book.md"] += "\nSee ![the error](figures/ch00_error.png \"Error\").\n";
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].line == 22);
    CHECK(problems[0].message == "figure figures/ch00_error.png does not exist");
}

TEST_CASE("book: a figure that is not embedded is reported") {
    Files files = in_sync();
    files["figures/ch00_unused.png"] = "PNG";
    files["figures/.gitkeep"] = "";
    const std::vector<Problem> problems = check(files);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].message.starts_with("figures/ch00_unused.png is not embedded in book.md"));
}

TEST_CASE("book: examples in code blocks and code spans are not used") {
    Files files = in_sync();
    files["book.md"] +=
        "\nWrite `![alt](figures/none.png)` to embed a figure, and\n\n"
        "````markdown\n<!-- listing: common/none.h#x -->\n```cpp\n```\n<!-- chapter: 99_none -->\n"
        "![alt](figures/none.png)\n````\n";
    CHECK_MESSAGE(check(files).empty(), all(check(files)));
}

TEST_CASE("book: every problem is reported") {
    Files files = in_sync();
    files["book.md"] = replaced(book_text, "#sqrt", "#gone");
    files["book.md"] = replaced(files["book.md"], "ch00_disk", "ch00_lost");
    files["chapters/01_more/main.cpp"] = "";
    const std::vector<Problem> problems = check(files);
    CHECK(problems.size() == 4);  // the anchor, the lost figure, the unembedded one, the chapter
    CHECK(mentions(problems, "gone"));
    CHECK(mentions(problems, "figures/ch00_lost.png does not exist"));
    CHECK(mentions(problems, "figures/ch00_disk.png is not embedded"));
    CHECK(mentions(problems, "chapters/01_more/"));
    CHECK(problems.front().line == 8);  // in the order of book.md, then the rest
    CHECK(problems.back().line == 0);
}
