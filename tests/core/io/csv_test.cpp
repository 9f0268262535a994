#include "core/io/csv.h"

#include "core/io/hole_csv.h"

#include <catch2/catch.hpp>

using namespace drillcal;

TEST_CASE("CSV: quoting, CRLF, BOM, comments, blank lines, trimming") {
  auto t = ParseCsv(
      "\xEF\xBB\xBFid, x ,y,z\r\n# comment\r\n\r\n\"P,1\",1,2,3\r\n\"say \"\"hi\"\"\",4,5,6",
      "t.csv");
  REQUIRE(t.ok());
  CHECK(t->header.size() == 4);
  CHECK(t->Column("X") == 1);
  REQUIRE(t->rows.size() == 2);
  CHECK(t->rows[0].fields[0] == "P,1");
  CHECK(t->rows[0].line == 4);
  CHECK(t->rows[1].fields[0] == "say \"hi\"");
  CHECK_FALSE(ParseCsv("a,b\n\"open,1\n", "t.csv").ok());
  CHECK_FALSE(ParseCsv("", "t.csv").ok());
  CHECK_FALSE(ParseCsv("a,b\nx\"y,1\n", "t.csv").ok());
}

TEST_CASE("Finite number parsing rejects NaN, inf, hex and trailing garbage") {
  CHECK(ParseFiniteDouble("1.5e3").value() == 1500.0);
  CHECK(ParseFiniteDouble(" -2.25 ").value() == -2.25);
  for (const char* bad :
       {"", "nan", "NaN", "inf", "-inf", "1e999", "0x10", "1.2.3", "12mm", "1,5"}) {
    INFO(bad);
    CHECK_FALSE(ParseFiniteDouble(bad).has_value());
  }
}

TEST_CASE("Hole CSV: optional columns and errors naming file and line") {
  auto h =
      ParseHoleCsv("id,x,y,z,nx,ny,nz,weight,role\nA,1,2,3,0,0,1,2,check\nB,4,5,6,,,,,\n", "h.csv");
  REQUIRE(h.ok());
  REQUIRE(h->holes.size() == 2);
  CHECK(h->holes[0].normal.has_value());
  CHECK(h->holes[0].weight == 2.0);
  CHECK(h->holes[0].role == HoleRole::kCheck);
  CHECK_FALSE(h->holes[1].normal.has_value());
  CHECK(h->line_of_id.at("B") == 3);
  auto err = [](const std::string& text) { return ParseHoleCsv(text, "h.csv").error().message; };
  CHECK(err("id,x,y,z,nx\nA,1,2,3,0\n").find("only some of nx,ny,nz") != std::string::npos);
  CHECK(err("id,x,y,z,weight\nA,1,2,3,-1\n").find("h.csv: line 2: id 'A': weight") !=
        std::string::npos);
  CHECK(err("id,x,y,z,role\nA,1,2,3,maybe\n").find("role 'maybe'") != std::string::npos);
  CHECK(err("id,x,y,z,nx,ny,nz\nA,1,2,3,0,,1\n").find("incomplete") != std::string::npos);
  CHECK(err("id,x,y,z\n,1,2,3\n").find("empty id") != std::string::npos);
  CHECK(err("id,x,y,z\nA,1,2,3,4\n").find("more fields") != std::string::npos);
}
