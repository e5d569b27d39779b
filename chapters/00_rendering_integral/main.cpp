#include "chapter.h"
TEST_CASE("placeholder") { CHECK(1 == 1); }
static void draw(mc::ChapterRun&) {}
int main(int argc, char** argv) { return mc::run_chapter(argc, argv, {"ch00", "The rendering integral", draw}); }
