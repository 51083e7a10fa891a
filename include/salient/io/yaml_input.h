// Helpers shared by the YAML readers (floor plans, sweeps, placements): how
// a node is named in an error message.
#ifndef SALIENT_IO_YAML_INPUT_H_
#define SALIENT_IO_YAML_INPUT_H_

#include <yaml-cpp/yaml.h>

#include <string>

namespace salient {

// Returns what `n` is, for "expected ..., got <this>" messages: the quoted
// scalar, "a list", "a mapping" or "nothing".
std::string DescribeYamlNode(const YAML::Node& n);

}  // namespace salient

#endif  // SALIENT_IO_YAML_INPUT_H_
