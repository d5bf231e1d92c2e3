// Dictionary reader: grammar, typed look-ups, errors.
#include "dictionary/Dictionary.H"
#include "errors/FatalError.H"

#include <gtest/gtest.h>

using namespace scour;

TEST(Dictionary, PlainNestedDictionary)
{
    const Dictionary d = Dictionary::parse(R"(
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
// comment
application     interFoam; /* block
comment */
endTime 1.5;
writeInterval 20;
run yes;
sub { a 1; b (1 2 3); }
)",
                                           "/case/system/controlDict");
    EXPECT_EQ(d.get<std::string>("application"), "interFoam");
    EXPECT_DOUBLE_EQ(d.get<double>("endTime"), 1.5);
    EXPECT_EQ(d.get<int>("writeInterval"), 20);
    EXPECT_TRUE(d.get<bool>("run"));
    EXPECT_EQ(d.subDict("sub").get<int>("a"), 1);
    EXPECT_EQ(d.subDict("sub").get<std::vector<int>>("b"), (std::vector<int>{1, 2, 3}));
    ASSERT_NE(d.header(), nullptr);
    EXPECT_EQ(d.header()->get<std::string>("object"), "controlDict");
    EXPECT_EQ(d.startLine(), 4);
    EXPECT_EQ(d.getOrDefault<double>("missing", 2.5), 2.5);
}
