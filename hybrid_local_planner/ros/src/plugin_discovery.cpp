#include "hybrid_local_planner/ros/plugin_discovery.h"

#include <ros/package.h>
#include <tinyxml2.h>

namespace hybrid_local_planner
{
std::vector<std::string> exportedPluginFilesOf(const std::string& package_xml, const std::string& base_package,
                                               const std::string& attribute)
{
  std::vector<std::string> files;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(package_xml.c_str()) != tinyxml2::XML_SUCCESS)
    return files;
  const tinyxml2::XMLElement* package = doc.FirstChildElement("package");
  const tinyxml2::XMLElement* exports = package ? package->FirstChildElement("export") : nullptr;
  if (!exports)
    return files;
  const std::string folder = package_xml.substr(0, package_xml.find_last_of('/'));
  for (const tinyxml2::XMLElement* e = exports->FirstChildElement(base_package.c_str()); e;
       e = e->NextSiblingElement(base_package.c_str()))
  {
    const char* value = e->Attribute(attribute.c_str());
    if (!value)
      continue;
    std::string file(value);
    const std::string prefix_token = "${prefix}";
    const auto at = file.find(prefix_token);
    if (at != std::string::npos)
      file.replace(at, prefix_token.size(), folder);
    files.push_back(file);
  }
  return files;
}

std::vector<std::string> findExportedPluginFiles(const std::string& base_package, const std::string& attribute)
{
  std::vector<std::string> files;
  std::vector<std::string> packages;
  if (!ros::package::getAll(packages))
    return files;
  for (const auto& package : packages)
  {
    const std::string path = ros::package::getPath(package);
    if (path.empty())
      continue;
    for (auto& file : exportedPluginFilesOf(path + "/package.xml", base_package, attribute))
      files.push_back(file);
  }
  return files;
}
}  // namespace hybrid_local_planner
