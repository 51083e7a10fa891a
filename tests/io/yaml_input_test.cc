#include "salient/io/yaml_input.h"

#include <gtest/gtest.h>

namespace salient {
namespace {

TEST(DescribeYamlNodeTest, NamesEveryKindOfNode) {
  EXPECT_EQ(DescribeYamlNode(YAML::Load("3.5")), "'3.5'");
  EXPECT_EQ(DescribeYamlNode(YAML::Load("[1, 2]")), "a list");
  EXPECT_EQ(DescribeYamlNode(YAML::Load("{a: 1}")), "a mapping");
  EXPECT_EQ(DescribeYamlNode(YAML::Load("~")), "nothing");
  EXPECT_EQ(DescribeYamlNode(YAML::Load("{a: 1}")["b"]), "nothing");
}

}  // namespace
}  // namespace salient
