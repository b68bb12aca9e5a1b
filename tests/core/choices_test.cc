// The choices' name tables: every value parses back from its name and prints as it, names
// are unique, unknown names are refused, and the schema allows exactly the table's names.
#include "core/choices.h"

#include <set>

#include <gtest/gtest.h>

#include "core/config/config_schema.h"

namespace vmsim {
namespace {

template <class E>
void expectRoundTripAndSchema(const char* key) {
  std::set<std::string> names;
  for (const ChoiceName<E>& c : ChoiceTable<E>::names) {
    E parsed{};
    ASSERT_TRUE(parseChoice(c.name, &parsed)) << c.name;
    EXPECT_EQ(parsed, c.value) << c.name;
    EXPECT_STREQ(choiceName(c.value), c.name);
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate name " << c.name;
  }
  E untouched = ChoiceTable<E>::names[0].value;
  EXPECT_FALSE(parseChoice("no-such-choice", &untouched));
  EXPECT_EQ(untouched, ChoiceTable<E>::names[0].value);
  const SchemaEntry* e = findSchemaEntry(key);
  ASSERT_NE(e, nullptr) << key;
  EXPECT_EQ(e->type, ValueType::Choice) << key;
  EXPECT_EQ(e->choices, choiceList<E>("|")) << key;
  E default_value{};
  EXPECT_TRUE(parseChoice(e->default_yaml, &default_value)) << key << " default " << e->default_yaml;
}

TEST(Choices, NamesRoundTripAndAreTheSchemasChoices) {
  expectRoundTripAndSchema<SolverMethod>("controller.method");
  expectRoundTripAndSchema<TaskSpace>("task.space");
  expectRoundTripAndSchema<TargetPath>("target.path");
  expectRoundTripAndSchema<OrientationMode>("target.orientation");
  expectRoundTripAndSchema<VehicleType>("vehicle.type");
  expectRoundTripAndSchema<SimMode>("sim.mode");
}

TEST(Choices, ListJoinsTheNamesInTableOrder) {
  EXPECT_EQ(choiceList<SolverMethod>(", "), "inverse, pinv, transpose, dls, wdls, sdls");
  EXPECT_EQ(choiceList<VehicleType>("|"), "none|floating|wheeled");
  EXPECT_STREQ(toString(SimMode::Dynamic), "dynamic");
}

}  // namespace
}  // namespace vmsim
