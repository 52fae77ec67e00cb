#pragma once
// Checks of a URDF that urdfdom does not make (or reports poorly): every number finite, names
// unique, joints naming existing links, a tree without loops, and the elements teletwin cannot
// carry over. Reads the XML with TinyXML (urdfdom's own parser), so line numbers are exact.

#include <map>
#include <string>
#include <vector>

namespace teletwin::importer {

// What the check learned about the file beyond "it is sound".
struct UrdfCheckReport {
  std::map<std::string, int> joint_order;  // joint name -> position in the file (0-based)
  std::vector<std::string> unsupported;    // "transmission 'x' (line 40)" etc., not carried over
};

// Checks the URDF file; throws ImportError naming the file, line, element and value on the first
// defect found.
UrdfCheckReport CheckUrdfFile(const std::string& path);

}  // namespace teletwin::importer
