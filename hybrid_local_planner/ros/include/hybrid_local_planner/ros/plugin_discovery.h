/**
 * @file plugin_discovery.h
 * @brief Finding the pluginlib description files of nav_core plugins.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_PLUGIN_DISCOVERY_H
#define HYBRID_LOCAL_PLANNER_ROS_PLUGIN_DISCOVERY_H

#include <string>
#include <vector>

namespace hybrid_local_planner
{
/**
 * @brief Plugin description files that packages export for a base package.
 *
 * Reads the `<export><base_package plugin="..."/></export>` tags of every package on the ROS
 * package path and returns the files they name, with `${prefix}` replaced by the package's
 * folder. pluginlib finds these files itself when the base package is installed; this lets the
 * harness load nav_core plugins on machines that have no nav_core package.
 *
 * @param base_package Name of the export tag, e.g. "nav_core".
 * @param attribute Attribute holding the file, normally "plugin".
 */
std::vector<std::string> findExportedPluginFiles(const std::string& base_package,
                                                 const std::string& attribute = "plugin");

/**
 * @brief The export entries of one package.xml file (exposed for tests).
 * @param package_xml Path of a package.xml.
 * @param base_package Export tag name.
 * @param attribute Attribute holding the file.
 * @return The files named there, `${prefix}` replaced by the folder of package_xml.
 */
std::vector<std::string> exportedPluginFilesOf(const std::string& package_xml, const std::string& base_package,
                                               const std::string& attribute = "plugin");
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_PLUGIN_DISCOVERY_H
