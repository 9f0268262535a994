// The JSON position index: the line of every value by its path, syntax errors with line and
// column, duplicate keys, and safety on hostile input (deep nesting, huge numbers, NaN text).
#include "core/workflow/json_positions.h"

#include <catch2/catch.hpp>

#include <string>

using drillcal::workflow::JsonPositionIndex;

TEST_CASE("the position index finds the line and column of every value by its path") {
  const std::string text =
      "{\n"
      "  \"a\": 1,\n"
      "  \"holes\": [\n"
      "    {\"id\": \"P1\", \"p_mm\": [1, 2,\n"
      "       3]},\n"
      "    {\"id\": \"P\\u0032\"}\n"
      "  ],\n"
      "  \"k\\u00e9y\": {\"x\": -0.5e-3}\n"
      "}\n";
  JsonPositionIndex index;
  REQUIRE_FALSE(index.Scan(text));
  CHECK(index.Find("")->line == 1);
  CHECK(index.Find("a")->line == 2);
  CHECK(index.Find("a")->column == 8);
  CHECK(index.Find("holes")->line == 3);
  CHECK(index.Find("holes[0].p_mm[1]")->line == 4);
  CHECK(index.Find("holes[0].p_mm[2]")->line == 5);
  CHECK(index.Find("holes[1].id")->line == 6);
  CHECK(index.Find("k\xc3\xa9y.x")->line == 8);  // escapes decoded as a JSON reader does
  // A missing path is found at its nearest enclosing value.
  CHECK_FALSE(index.Contains("holes[1].p_mm"));
  CHECK(index.Find("holes[1].p_mm")->line == 6);
  CHECK(index.Find("nothing.here[3]")->line == 1);
  CHECK(index.duplicates().empty());
}

TEST_CASE("syntax errors have a line, a column and a reason") {
  const auto error = [](const std::string& text) {
    JsonPositionIndex index;
    auto e = index.Scan(text);
    REQUIRE(e);
    return *e;
  };
  auto e = error("{\n  \"a\": 1\n  \"b\": 2\n}");
  CHECK(e.at.line == 3);
  CHECK(e.at.column == 3);
  CHECK(e.message.find("end of line 2") != std::string::npos);
  e = error("[1, 2,]");
  CHECK(e.message.find("trailing comma") != std::string::npos);
  e = error("{\"a\": tru}");
  CHECK(e.at.column == 7);
  e = error("{\"a\": \"no end");
  CHECK(e.message.find("ends inside a string") != std::string::npos);
  e = error("{\"a\": \"line\nbreak\"}");
  CHECK(e.message.find("control character") != std::string::npos);
  e = error("{\"a\": NaN}");
  CHECK(e.message.find("NaN") != std::string::npos);
  e = error("{\"a\": Infinity}");
  CHECK(e.message.find("Infinity") != std::string::npos);
  e = error("{\"a\": 1e400}");
  CHECK(e.message.find("too large") != std::string::npos);
  e = error("{\"a\": 012}");
  CHECK(e.message.find("start with 0") != std::string::npos);
  e = error("{\"a\": \"\\ud800\"}");
  CHECK(e.message.find("surrogate") != std::string::npos);
  e = error("{} {}");
  CHECK(e.message.find("after the end") != std::string::npos);
  e = error("   ");
  CHECK(e.message.find("empty") != std::string::npos);
  // A byte-order mark is skipped.
  JsonPositionIndex index;
  CHECK_FALSE(index.Scan("\xEF\xBB\xBF{\"a\": 1}"));
}

TEST_CASE("deep nesting is refused without recursion trouble, repeated keys are listed") {
  JsonPositionIndex index;
  const std::string deep(200000, '[');
  auto e = index.Scan(deep);
  REQUIRE(e);
  CHECK(e->message.find("nested deeper than 64 levels") != std::string::npos);
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += "{\"a\":";
  e = index.Scan(objects);
  REQUIRE(e);
  CHECK(e->message.find("nested deeper") != std::string::npos);
  std::string ok;
  for (int i = 0; i < 64; ++i) ok += "[";
  for (int i = 0; i < 64; ++i) ok += "]";
  CHECK_FALSE(index.Scan(ok));

  REQUIRE_FALSE(index.Scan("{\"a\": 1,\n \"b\": {\"c\": 1, \"c\": 2},\n \"a\": 3}"));
  REQUIRE(index.duplicates().size() == 2);
  CHECK(index.duplicates()[0].path == "b.c");
  CHECK(index.duplicates()[1].path == "a");
  CHECK(index.duplicates()[1].first.line == 1);
  CHECK(index.duplicates()[1].second.line == 3);
  CHECK(index.Find("a")->line == 3);  // the value a reader uses is the last
}
