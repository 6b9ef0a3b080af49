// Tests of the s-expression parser: structure, atoms, strings, numbers and every error kind.
#include "rcss_client/protocol/sexpr.hpp"

#include <gtest/gtest.h>

namespace rcss::protocol {
namespace {

TEST(SParser, ParsesNestedListsAtomsAndStrings) {
  SParser parser;
  SDocument doc;
  const std::string msg = R"((see 12 ((f c) 10.2 -3) ((p "Takers" 1) 6 0)))";
  ASSERT_FALSE(parser.parse(msg, doc).has_value());
  const SNode* see = doc.first();
  ASSERT_NE(see, nullptr);
  EXPECT_EQ(doc.head(*see), "see");
  EXPECT_EQ(see->child_count, 4u);
  EXPECT_EQ(to_int(*doc.child(*see, 1)).value(), 12);
  const SNode* player = doc.child(*see, 3);
  const SNode* name = doc.first_child(*player);
  EXPECT_EQ(doc.head(*name), "p");
  EXPECT_TRUE(doc.child(*name, 1)->is_string());
  EXPECT_EQ(doc.child(*name, 1)->text, "Takers");
  EXPECT_EQ(to_double(*doc.child(*player, 1)).value(), 6.0);
  EXPECT_EQ(see->text, msg);
}

TEST(SParser, SeveralTopLevelExpressionsAndNulTerminator) {
  SParser parser;
  SDocument doc;
  const std::string msg("(dash 100)(turn_neck 10)\0(junk", 31);
  ASSERT_FALSE(parser.parse(msg, doc).has_value());
  EXPECT_EQ(doc.root().child_count, 2u);
  EXPECT_EQ(doc.head(*doc.next(*doc.first())), "turn_neck");
}

TEST(SParser, RefusesMalformedInputWithKindAndOffset) {
  struct Case {
    std::string text;
    ErrorKind kind;
    std::size_t offset;
  };
  const Case cases[] = {
      {"", ErrorKind::kEmpty, 0},
      {"   ", ErrorKind::kEmpty, 0},
      {"(see 1", ErrorKind::kUnbalanced, 0},
      {"(see 1))", ErrorKind::kUnexpectedClose, 7},
      {"(say \"abc)", ErrorKind::kUnterminatedString, 5},
      {"(a) junk", ErrorKind::kTrailingGarbage, 4},
      {std::string(40, '(') + std::string(40, ')'), ErrorKind::kTooDeep, 32},
      {std::string(kMaxMessageBytes + 1, 'x'), ErrorKind::kTooLong, kMaxMessageBytes},
  };
  SParser parser;
  SDocument doc;
  for (const auto& c : cases) {
    const auto err = parser.parse(c.text, doc);
    ASSERT_TRUE(err.has_value()) << c.text.substr(0, 50);
    EXPECT_EQ(err->kind, c.kind) << err->to_string();
    EXPECT_EQ(err->offset, c.offset) << err->to_string();
    EXPECT_FALSE(err->to_string().empty());
  }
}

TEST(SNodeNumbers, RefusesNanInfJunkAndOverflow) {
  SParser parser;
  SDocument doc;
  ASSERT_FALSE(parser.parse("(x nan inf 1e999 12abc -3.5 +2 99999999999)", doc).has_value());
  const SNode* x = doc.first();
  EXPECT_FALSE(to_double(*doc.child(*x, 1)));
  EXPECT_FALSE(to_double(*doc.child(*x, 2)));
  EXPECT_FALSE(to_double(*doc.child(*x, 3)));
  EXPECT_FALSE(to_double(*doc.child(*x, 4)));
  EXPECT_DOUBLE_EQ(to_double(*doc.child(*x, 5)).value(), -3.5);
  EXPECT_DOUBLE_EQ(to_double(*doc.child(*x, 6)).value(), 2.0);
  EXPECT_FALSE(to_int(*doc.child(*x, 7)));
}

}  // namespace
}  // namespace rcss::protocol
