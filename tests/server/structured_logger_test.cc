// StructuredLogger: text key=value lines and JSON lines that parse.
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/logging/structured_logger.h"

namespace graspd::server {
namespace {

TEST(StructuredLoggerTest, JsonLinesParseAndKeepFieldTypes) {
  std::ostringstream out;
  {
    StructuredLogger logger(LogFormat::kJson, "info", &out);
    logger.Log(LogSeverity::kInfo, "call",
               {{"method", std::string("/a/B")},
                {"request_id", std::string("id \"quoted\"\n")},
                {"duration_ms", 1.5},
                {"count", std::int64_t{3}},
                {"ok", true}});
    logger.Log(LogSeverity::kDebug, "hidden", {});  // below the level
  }
  std::istringstream lines(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  const nlohmann::json j = nlohmann::json::parse(line);
  EXPECT_EQ(j["event"], "call");
  EXPECT_EQ(j["level"], "info");
  EXPECT_TRUE(j.contains("ts"));
  EXPECT_EQ(j["method"], "/a/B");
  EXPECT_EQ(j["request_id"], "id \"quoted\"\n");
  EXPECT_DOUBLE_EQ(j["duration_ms"].get<double>(), 1.5);
  EXPECT_EQ(j["count"], 3);
  EXPECT_EQ(j["ok"], true);
  EXPECT_FALSE(std::getline(lines, line));  // the debug line was filtered
}

TEST(StructuredLoggerTest, TextLinesAreKeyValue) {
  std::ostringstream out;
  StructuredLogger logger(LogFormat::kText, "debug", &out);
  logger.Log(LogSeverity::kWarn, "call",
             {{"code", std::string("INVALID_ARGUMENT")}, {"error", std::string("a b")}});
  const std::string text = out.str();
  EXPECT_NE(text.find(" warning call code=INVALID_ARGUMENT error=\"a b\""), std::string::npos)
      << text;
}

}  // namespace
}  // namespace graspd::server
