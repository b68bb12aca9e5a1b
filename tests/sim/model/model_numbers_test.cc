// nan and inf in a model's numbers are refused at their attribute; names are left alone.
#include "sim/model/model_numbers.h"

#include <gtest/gtest.h>

#include "core/config/config_schema.h"

namespace vmsim::model_numbers_test {
namespace {

std::string refusal(const std::string& text) {
  try {
    checkFiniteNumbers(parseXmlText(text, "arm.xml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelNumbers, NanAndInfAreRefusedAtTheirAttribute) {
  EXPECT_EQ(refusal("<mujoco>\n<worldbody>\n<body name=\"b\" pos=\"0 0 nan\"/>\n</worldbody>\n</mujoco>\n"),
            "arm.xml:3: <body name='b'>: attribute 'pos' = '0 0 nan': not finite; allowed: finite numbers (MuJoCo "
            "2.2.2 reads nan and inf and compiles a model that fails when it runs)");
  EXPECT_NE(
      refusal("<mujoco>\n<option gravity=\"0 0 -Inf\"/>\n</mujoco>\n").find("arm.xml:2: <option>: attribute 'gravity'"),
      std::string::npos);
  EXPECT_NE(
      refusal("<robot name=\"r\">\n<link name=\"l\"><inertial><mass value=\"NaN\"/></inertial></link>\n</robot>\n")
          .find("arm.xml:2: <mass>: attribute 'value' = 'NaN': not finite"),
      std::string::npos);
}

TEST(ModelNumbers, NamesThatReadAsNumbersAreNames) {
  EXPECT_EQ(refusal("<mujoco>\n<worldbody>\n<body name=\"inf\"><joint name=\"nan\"/><geom size=\".1\"/></body>\n"
                    "</worldbody>\n<actuator><motor joint=\"nan\"/></actuator>\n</mujoco>\n"),
            "");
  EXPECT_EQ(refusal("<mujoco>\n<worldbody>\n<body pos=\"1e300 0 -1.5e-3\"/>\n</worldbody>\n</mujoco>\n"), "");
}

}  // namespace
}  // namespace vmsim::model_numbers_test
