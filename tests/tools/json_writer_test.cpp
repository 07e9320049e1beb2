#include "tools/gnplab/json_writer.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace gnplab {

TEST(JsonWriter, NestedDocument) {
  JsonWriter j;
  j.beginObject().field("a", 1).field("s", "q\"\\\n\x01").key("list").beginArray().value(0.5).value(true).endArray();
  j.key("empty").beginObject().endObject();
  j.field("nan", std::numeric_limits<double>::quiet_NaN()).endObject();
  EXPECT_EQ(j.str(),
            "{\n  \"a\": 1,\n  \"s\": \"q\\\"\\\\\\n\\u0001\",\n  \"list\": [\n    0.5,\n    true\n  ],\n"
            "  \"empty\": {},\n  \"nan\": null\n}\n");
}

}  // namespace gnplab
