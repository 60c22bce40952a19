#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "hybrid_local_planner/ros/plugin_discovery.h"

namespace
{
std::string writeTempPackageXml(const std::string& body)
{
  char dir_template[] = "/tmp/hlp_discovery_XXXXXX";
  const std::string dir = mkdtemp(dir_template);
  const std::string path = dir + "/package.xml";
  std::ofstream(path) << body;
  return path;
}
}  // namespace

TEST(PluginDiscovery, ReadsEveryExportOfTheBasePackageAndExpandsPrefix)
{
  const std::string xml = writeTempPackageXml(
      "<package format=\"3\"><name>p</name><export>"
      "<nav_core plugin=\"${prefix}/a.xml\"/>"
      "<other_base plugin=\"${prefix}/not_this.xml\"/>"
      "<nav_core plugin=\"${prefix}/sub/b.xml\"/>"
      "<nav_core something_else=\"x\"/>"
      "</export></package>");
  const std::string folder = xml.substr(0, xml.find_last_of('/'));
  const auto files = hybrid_local_planner::exportedPluginFilesOf(xml, "nav_core");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], folder + "/a.xml");
  EXPECT_EQ(files[1], folder + "/sub/b.xml");
}

TEST(PluginDiscovery, MissingOrMalformedFilesGiveNothing)
{
  EXPECT_TRUE(hybrid_local_planner::exportedPluginFilesOf("/nonexistent/package.xml", "nav_core").empty());
  const std::string broken = writeTempPackageXml("<package><export><nav_core plugin=");
  EXPECT_TRUE(hybrid_local_planner::exportedPluginFilesOf(broken, "nav_core").empty());
  const std::string no_export = writeTempPackageXml("<package format=\"3\"><name>p</name></package>");
  EXPECT_TRUE(hybrid_local_planner::exportedPluginFilesOf(no_export, "nav_core").empty());
}

TEST(PluginDiscovery, FindsThisPackagesTestPluginOnThePackagePath)
{
  // The package's own package.xml exports test/ros/test_plugins.xml for nav_core.
  const auto files = hybrid_local_planner::findExportedPluginFiles("nav_core");
  bool found = false;
  for (const auto& f : files)
    found = found || f.find("test/ros/test_plugins.xml") != std::string::npos;
  EXPECT_TRUE(found) << "ROS_PACKAGE_PATH must contain this package";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
