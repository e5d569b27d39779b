// book_tool check ROOT   — is book.md in sync with the sources and figures/?
// book_tool update ROOT  — copy the sources into book.md's listings.
// Exit status: 0 in sync (or updated), 1 problems found, 2 bad usage.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "book.h"

namespace fs = std::filesystem;

namespace {

std::optional<std::string> read_text(const fs::path& path) {
    std::error_code error;
    if (!fs::is_regular_file(path, error)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw std::runtime_error("cannot read " + path.string());
    return text.str();
}

// Via a temporary file beside it, so that book.md is never half-written.
void write_text(const fs::path& path, const std::string& text) {
    fs::path temporary = path;
    temporary += ".part";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.flush();
        if (!out) {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw std::runtime_error("cannot write " + temporary.string());
        }
    }
    std::error_code error;
    fs::rename(temporary, path, error);
    if (error) {
        fs::remove(temporary, error);
        throw std::runtime_error("cannot replace " + path.string());
    }
}

// Names of the entries of `dir` that satisfy `keep`; none if there is no dir.
template <class Keep>
std::vector<std::string> entries(const fs::path& dir, Keep keep) {
    std::vector<std::string> names;
    std::error_code error;
    if (!fs::is_directory(dir, error)) return names;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir))
        if (keep(entry)) names.push_back(entry.path().filename().string());
    return names;
}

mc::book::Project on_disk(const fs::path& root) {
    mc::book::Project project;
    project.book = read_text(root / "book.md").value();
    project.read = [root](const std::string& path) { return read_text(root / path); };
    project.exists = [root](const std::string& path) {
        std::error_code error;
        return fs::is_regular_file(root / path, error);
    };
    project.chapter_folders = entries(root / "chapters", [](const fs::directory_entry& entry) {
        std::error_code error;
        return entry.is_directory() && fs::is_regular_file(entry.path() / "main.cpp", error);
    });
    project.figure_files =
        entries(root / "figures", [](const fs::directory_entry& entry) { return entry.is_regular_file(); });
    return project;
}

void print(const std::vector<mc::book::Problem>& problems) {
    for (const mc::book::Problem& problem : problems) std::cerr << mc::book::to_string(problem) << '\n';
}

bool has_drift(const std::vector<mc::book::Problem>& problems) {
    for (const mc::book::Problem& problem : problems)
        if (!problem.detail.empty()) return true;
    return false;
}

std::string count(int n, const std::string& noun) {
    return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

int check(const fs::path& root) {
    const mc::book::Report report = mc::book::check_book(on_disk(root));
    print(report.problems);
    if (!report.problems.empty()) {
        std::cerr << "book: " << count(static_cast<int>(report.problems.size()), "problem") << " in "
                  << (root / "book.md").string() << '\n';
        if (has_drift(report.problems))
            std::cerr << "book: to copy the sources into book.md, run: "
                         "cmake --build <build dir> --target update-book\n";
        return 1;
    }
    std::cout << "book: " << count(report.listings, "listing") << ", " << count(report.chapters, "chapter")
              << ", " << count(report.figures, "figure") << " in sync\n";
    return 0;
}

int update(const fs::path& root) {
    const mc::book::Project project = on_disk(root);
    const mc::book::Update result = mc::book::update_book(project);
    if (result.book != project.book) write_text(root / "book.md", result.book);
    print(result.problems);
    std::cout << "book: " << result.changed << " of " << count(result.listings, "listing") << " updated\n";
    return result.problems.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string command = argc == 3 ? argv[1] : "";
    if (command != "check" && command != "update") {
        std::cerr << "usage: book_tool check|update ROOT (ROOT holds book.md)\n";
        return 2;
    }
    const fs::path root = argv[2];
    std::error_code error;
    if (!fs::is_regular_file(root / "book.md", error)) {
        std::cerr << "book_tool: " << (root / "book.md").string() << " does not exist\n";
        return 2;
    }
    try {
        return command == "check" ? check(root) : update(root);
    } catch (const std::exception& failure) {
        std::cerr << "book_tool: " << failure.what() << '\n';
        return 1;
    }
}
