// The one JSON output policy (sinew/io/json_check.hpp): the first non-finite number is found and
// named by its JSON pointer, and the glTF writer refuses to write one.
#include "sinew/io/json_check.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sinew/io/export.hpp"
#include "sinew/io/xml.hpp"
#include "test_util.hpp"

namespace sinew {
namespace {

using json = nlohmann::ordered_json;

TEST(JsonCheck, FindsTheFirstNonFiniteNumberByItsPointer) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(first_non_finite(json{{"a", 1.5}, {"b", {1, 2, 3}}, {"c", "text"}, {"d", nullptr}}), std::nullopt);
  json j = {{"scene", "s"}, {"characters", json::array({{{"id", "a"}, {"muscles", json::array({{{"center", {0.0, nan, inf}}}})}}})}};
  EXPECT_EQ(first_non_finite(j), "/characters/0/muscles/0/center/1");
  // Document order: an earlier member is found before a later, deeper one.
  json k = {{"x", {{"y", {1.0, {{"z", inf}}}}}}, {"w", nan}};
  EXPECT_EQ(first_non_finite(k), "/x/y/1/z");
  // RFC 6901 escapes '~' and '/' in member names.
  EXPECT_EQ(first_non_finite(json{{"a/b~c", -inf}}), "/a~1b~0c");
  EXPECT_EQ(first_non_finite(json(nan)), "");  // the whole document
  // Unordered objects too, and nesting deeper than any recursion would take.
  nlohmann::json deep = nlohmann::json::array();
  nlohmann::json* inner = &deep;
  for (int i = 1; i < 10000; ++i) inner = &inner->emplace_back(nlohmann::json::array());
  inner->push_back(nan);
  const std::optional<std::string> at = first_non_finite(deep);
  ASSERT_TRUE(at);
  EXPECT_EQ(at->size(), 20000u);  // "/0" a level
}

// A recording that holds a NaN exports nothing: the writer returns an error before any bytes.
TEST(JsonCheck, GltfRefusesANonFiniteValue) {
  Result<Skeleton> sk = load_skeleton(test::models_dir() + "/arm.xml");
  ASSERT_TRUE(sk);
  Recording rec(sk->shared_rig(), 30.0);
  rec.add(sk.value());
  sk->update(1.0 / 30.0);
  rec.add(sk.value());
  ASSERT_TRUE(export_gltf(rec, GltfContainer::gltf));
  for (GltfContainer container : {GltfContainer::gltf, GltfContainer::glb}) {
    Recording bad = rec;
    bad.activation[1] = std::nan("");
    Result<std::string> out = export_gltf(bad, container);
    ASSERT_FALSE(out);
    EXPECT_NE(out.errors().front().message.find("not finite"), std::string::npos) << out.errors().front().message;
    // A double past single precision's range is not finite in the float buffer either.
    Recording far = rec;
    far.start[0].x = 1e39;
    Result<std::string> o2 = export_gltf(far, container);
    ASSERT_FALSE(o2);
    EXPECT_NE(o2.errors().front().message.find("single precision"), std::string::npos) << o2.errors().front().message;
  }
}

}  // namespace
}  // namespace sinew
