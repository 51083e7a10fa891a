#include "salient/io/yaml_input.h"

namespace salient {

std::string DescribeYamlNode(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:  // Null, Undefined
      return "nothing";
  }
}

}  // namespace salient
