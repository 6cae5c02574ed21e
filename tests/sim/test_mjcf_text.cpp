#include <gtest/gtest.h>

#include "rmpcatch/sim/mjcf_text.hpp"

using namespace rmpcatch::sim;

TEST(MjcfText, RemoveGeomsDropsTheNamedGeomsAndNothingElse) {
  const std::string xml =
      "<mujoco>\n"
      "  <default><geom contype=\"0\"/></default>\n"
      "  <!-- <geom name=\"a\" type=\"sphere\"/> a comment is not a geom -->\n"
      "  <body name=\"b\">\n"
      "    <geom name=\"a\" type=\"sphere\" size=\"1\"/>\n"
      "    <geom type=\"box\" name='keep' size=\"1 1 1\"/>\n"
      "    <geom name=\"c\" size=\"1\"></geom><site name=\"s\"/>\n"
      "    <geometry name=\"a\"/>\n"
      "  </body>\n"
      "</mujoco>\n";
  std::set<std::string> removed;
  const std::string out = removeGeoms(xml, {"a", "c", "absent"}, &removed);
  EXPECT_EQ(removed, (std::set<std::string>{"a", "c"}));
  EXPECT_EQ(out,
            "<mujoco>\n"
            "  <default><geom contype=\"0\"/></default>\n"
            "  <!-- <geom name=\"a\" type=\"sphere\"/> a comment is not a geom -->\n"
            "  <body name=\"b\">\n"
            "    <geom type=\"box\" name='keep' size=\"1 1 1\"/>\n"
            "    <site name=\"s\"/>\n"
            "    <geometry name=\"a\"/>\n"
            "  </body>\n"
            "</mujoco>\n");
}

TEST(MjcfText, RemoveTexturesDropsEveryTextureAndTheMaterialsReferencesToThem) {
  const std::string xml =
      "<mujoco><asset>\n"
      "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" width=\"256\" height=\"256\"/>\n"
      "    <!-- <texture name=\"old\"/> -->\n"
      "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\"></texture>\n"
      "    <material name=\"ground\" texture=\"grid\" texrepeat=\"40 40\" reflectance=\"0\"/>\n"
      "    <material name='plain' rgba='1 0 0 1'/><material name='m' texture = 'grid'/>\n"
      "    <texturefile name=\"not a texture\"/>\n"
      "</asset></mujoco>\n";
  EXPECT_EQ(removeTextures(xml),
            "<mujoco><asset>\n"
            "    <!-- <texture name=\"old\"/> -->\n"
            "    <material name=\"ground\" texrepeat=\"40 40\" reflectance=\"0\"/>\n"
            "    <material name='plain' rgba='1 0 0 1'/><material name='m'/>\n"
            "    <texturefile name=\"not a texture\"/>\n"
            "</asset></mujoco>\n");
}

TEST(MjcfText, IncludedFilesAreListedInDocumentOrderOutsideComments) {
  const std::string xml =
      "<mujoco><!-- <include file=\"old.xml\"/> --><include file=\"a.xml\"/>\n"
      "<worldbody/><include  file = 'sub/b.xml' /></mujoco>";
  EXPECT_EQ(includedFiles(xml), (std::vector<std::string>{"a.xml", "sub/b.xml"}));
}

TEST(MjcfText, SetAttributesReplacesOrAddsOnTheNamedElementOnly) {
  const std::string xml = "<hfield name=\"other\" nrow=\"3\"/><hfield name=\"terrain\" nrow=\"3\"/>";
  EXPECT_EQ(setAttributes(xml, "hfield", "terrain", {{"nrow", "5"}, {"ncol", "7"}}),
            "<hfield name=\"other\" nrow=\"3\"/><hfield name=\"terrain\" nrow=\"5\" ncol=\"7\"/>");
}
