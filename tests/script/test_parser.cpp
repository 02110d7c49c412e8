// The structure program parser: statements, expressions, and located syntax errors.
#include <phigs/script/parser.hpp>

#include <gtest/gtest.h>

using namespace phigs::script;

namespace {

Program parsed(const SourceFile& file) { return parse(file); }

/// The rendered diagnostic of a syntax error in `text` (file "t.phs"), or "" if it parses.
std::string syntaxError(const std::string& text) {
  const SourceFile file{"t.phs", text};
  try {
    parse(file);
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Syntax);
    return e.diagnostic();
  }
  return {};
}

}  // namespace

TEST(Parser, StatementNamesAreCaseInsensitiveAndArgumentsKeepTheirSpelling) {
  const SourceFile file{"t.phs", "set Local transformation 3 (L41, rep)\n"};
  const Program p = parsed(file);
  ASSERT_EQ(p.statements.size(), 1u);
  const Statement& s = p.statements[0];
  EXPECT_EQ(s.kind, Statement::Kind::Call);
  EXPECT_EQ(s.name, "SET LOCAL TRANSFORMATION 3");
  ASSERT_EQ(s.args.size(), 2u);
  EXPECT_EQ(s.args[0].kind, Expr::Kind::Name);
  EXPECT_EQ(s.args[0].text, "L41");
  EXPECT_EQ(s.args[1].text, "rep");
}

TEST(Parser, StatementsWithoutArgumentsNeedNoParentheses) {
  const SourceFile file{"t.phs", "CLOSE STRUCTURE\nINQUIRE ELEMENT POINTER\n"};
  const Program p = parsed(file);
  ASSERT_EQ(p.statements.size(), 2u);
  EXPECT_EQ(p.statements[0].name, "CLOSE STRUCTURE");
  EXPECT_TRUE(p.statements[1].args.empty());
}

TEST(Parser, TheSeedListingParsesWithOnlyOpenAndCloseStructureAdded) {
  // The listing of example 19.1 exactly as the seed prints it (Slovak comments included).
  const SourceFile file{"seed.phs",
                        "OPEN STRUCTURE (4)\n"
                        "/* pre štruktúru 4 */\n"
                        "SET LOCAL TRANSFORMATION 3 (L41, REPLACE)\n"
                        "SET GLOBAL TRANSFORMATION 3 (G41)\n"
                        "EXECUTE STRUCTURE (6)\n"
                        "SET LOCAL TRANSFORMATION 3 (L42, POSTCONCATENATE)\n"
                        "EXECUTE STRUCTURE (7)\n"
                        "CLOSE STRUCTURE\n"
                        "OPEN STRUCTURE (6)\n"
                        "/* pre štruktúru 6 */\n"
                        "SET LOCAL TRANSFORMATION 3 (L61, REPLACE)\n"
                        "SET GLOBAL TRANSFORMATION 3 (G61)\n"
                        "CLOSE STRUCTURE\n"
                        "OPEN STRUCTURE (7)\n"
                        "/* pre štruktúru 7 */\n"
                        "SET LOCAL TRANSFORMATION 3 (L71, REPLACE)\n"
                        "SET LOCAL TRANSFORMATION 3 (L72, PRECONCATENATE)\n"
                        "EXECUTE STRUCTURE (10) /* prechod ďalšou podštruktúrou */\n"
                        "CLOSE STRUCTURE\n"};
  const Program p = parsed(file);
  ASSERT_EQ(p.statements.size(), 16u);
  EXPECT_EQ(p.statements[14].name, "EXECUTE STRUCTURE");
  EXPECT_EQ(p.statements[14].args[0].number, 10.0);
}

TEST(Parser, LineCommentsEndAtTheNewline) {
  const SourceFile file{"t.phs", "LABEL (1) // komentár: ľščťžýáíé\nLABEL (2)\n"};
  EXPECT_EQ(parsed(file).statements.size(), 2u);
}

TEST(Parser, MatrixDefinitionIsAProductOfMatrixFunctions) {
  const SourceFile file{"t.phs", "MATRIX L41 = TRANSLATE 3 (1, 2, 0) * ROTATE Z (30)\n"};
  const Program p = parsed(file);
  ASSERT_EQ(p.statements.size(), 1u);
  const Statement& s = p.statements[0];
  EXPECT_EQ(s.kind, Statement::Kind::MatrixDefinition);
  EXPECT_EQ(s.name, "L41");
  const Expr& product = s.args[0];
  ASSERT_EQ(product.kind, Expr::Kind::Binary);
  EXPECT_EQ(product.op, '*');
  EXPECT_EQ(product.items[0].kind, Expr::Kind::Call);
  EXPECT_EQ(product.items[0].text, "TRANSLATE 3");
  EXPECT_EQ(product.items[0].items.size(), 3u);
  EXPECT_EQ(product.items[1].text, "ROTATE Z");
}

TEST(Parser, MatrixLiteralEntriesAreSignedNumbersSeparatedByBlanksCommasOrSemicolons) {
  const SourceFile file{"t.phs", "MATRIX M = [1 -2 3 4; 5, 6 7 8\n 9 10 11 12 -0 0 0 1]\n"};
  const Program parsedProgram = parsed(file);
  const Expr& m = parsedProgram.statements[0].args[0];
  ASSERT_EQ(m.kind, Expr::Kind::MatrixLiteral);
  ASSERT_EQ(m.items.size(), 16u);
  EXPECT_EQ(m.items[1].kind, Expr::Kind::Negate);
  EXPECT_EQ(m.items[1].items[0].number, 2.0);
}

TEST(Parser, NewlinesInsideParenthesesContinueTheStatement) {
  const SourceFile file{"t.phs", "POLYLINE 3 ((0, 0, 0),\n            (1, 0, 0))\nLABEL (3)\n"};
  const Program p = parsed(file);
  ASSERT_EQ(p.statements.size(), 2u);
  EXPECT_EQ(p.statements[0].args.size(), 2u);
}

TEST(Parser, TuplesNestAndParenthesesAroundOneValueOnlyGroup) {
  const SourceFile file{"t.phs", "FILL AREA SET 3 (((0,0,0), (1,0,0)), ((2,2,2)))\n"};
  const Program parsedProgram = parsed(file);
  const Statement& s = parsedProgram.statements[0];
  ASSERT_EQ(s.args.size(), 2u);
  EXPECT_EQ(s.args[0].kind, Expr::Kind::Tuple);
  EXPECT_EQ(s.args[0].items.size(), 2u);
  EXPECT_EQ(s.args[1].kind, Expr::Kind::Tuple);  // ((2,2,2)) is the point itself
  EXPECT_EQ(s.args[1].items.size(), 3u);
}

TEST(Parser, AnglesMayCarryARadOrDegUnit) {
  const SourceFile file{"t.phs", "MATRIX R = ROTATE X (0.5 rad) * ROTATE Y (90 deg)\n"};
  const Program parsedProgram = parsed(file);
  const Expr& product = parsedProgram.statements[0].args[0];
  EXPECT_EQ(product.items[0].items[0].kind, Expr::Kind::Unit);
  EXPECT_EQ(product.items[0].items[0].op, 'r');
  EXPECT_EQ(product.items[1].items[0].op, 'd');
}

TEST(Parser, ForLoopHasRangeStepAndBody) {
  const SourceFile file{"t.phs", "FOR i = 1 TO 10 STEP 2\n  LABEL (i * 2 + 1)\nEND FOR\nLABEL (0)\n"};
  const Program p = parsed(file);
  ASSERT_EQ(p.statements.size(), 2u);
  const Statement& loop = p.statements[0];
  EXPECT_EQ(loop.kind, Statement::Kind::For);
  EXPECT_EQ(loop.name, "i");
  EXPECT_EQ(loop.args.size(), 3u);
  ASSERT_EQ(loop.body.size(), 1u);
  EXPECT_EQ(loop.body[0].args[0].kind, Expr::Kind::Binary);
  EXPECT_EQ(loop.body[0].args[0].op, '+');  // i * 2 + 1 = (i * 2) + 1
}

TEST(Parser, StringsDecodeEscapes) {
  const SourceFile file{"t.phs", R"(APPLICATION DATA ("a\"b\\c\n\x41"))"
                                 "\n"};
  EXPECT_EQ(parsed(file).statements[0].args[0].text, "a\"b\\c\nA");
}

TEST(Parser, LocationsCountLinesAndUtf8Characters) {
  const SourceFile file{"t.phs", "\n/* ľš */ LABEL (1)\n"};
  const Program parsedProgram = parsed(file);
  const Statement& s = parsedProgram.statements[0];
  EXPECT_EQ(s.where.line, 2);
  EXPECT_EQ(s.where.column, 10);
}

// ---- syntax errors: location, message, source line and caret

TEST(ParserError, UnterminatedCommentPointsAtItsStart) {
  EXPECT_EQ(syntaxError("LABEL (1)\n  /* never closed\nLABEL (2)\n"),
            "t.phs:2:3: error: unterminated comment: '/*' has no matching '*/'\n"
            "  /* never closed\n"
            "  ^\n");
}

TEST(ParserError, BinaryJunkIsAnUnexpectedByte) {
  EXPECT_EQ(syntaxError(std::string("LABEL (1)\nLA\x01"
                                    "BEL\n")),
            "t.phs:2:3: error: unexpected character byte 0x01\n"
            "LA?BEL\n"
            "  ^\n");
}

TEST(ParserError, MissingClosingParenthesis) {
  EXPECT_EQ(syntaxError("LABEL (1 2)\n"),
            "t.phs:1:10: error: expected ',' or ')' in the argument list, found number '2'\n"
            "LABEL (1 2)\n"
            "         ^\n");
}

TEST(ParserError, UnclosedParenthesisReachesEndOfFile) {
  EXPECT_EQ(syntaxError("LABEL (1\n"),
            "t.phs:2:1: error: expected ',' or ')' in the argument list, found end of file\n"
            "\n"
            "^\n");
}

TEST(ParserError, TextAfterTheArgumentList) {
  EXPECT_EQ(syntaxError("CLOSE STRUCTURE )\n"),
            "t.phs:1:17: error: expected end of line after 'CLOSE STRUCTURE', found ')'\n"
            "CLOSE STRUCTURE )\n"
            "                ^\n");
}

TEST(ParserError, StatementMustStartWithAName) {
  EXPECT_EQ(syntaxError("(4)\n"),
            "t.phs:1:1: error: expected a statement (a PHIGS function name), found '('\n(4)\n^\n");
}

TEST(ParserError, EndForWithoutFor) {
  EXPECT_EQ(syntaxError("END FOR\n"), "t.phs:1:1: error: END FOR without a matching FOR\nEND FOR\n^\n");
}

TEST(ParserError, ForWithoutEndFor) {
  EXPECT_EQ(syntaxError("FOR i = 1 TO 2\nLABEL (i)\n"), "t.phs:3:1: error: expected END FOR before end of file\n\n^\n");
}

TEST(ParserError, ForNeedsTo) {
  EXPECT_EQ(syntaxError("FOR i = 1 UNTIL 2\n"),
            "t.phs:1:11: error: expected TO in FOR loop, found 'UNTIL'\nFOR i = 1 UNTIL 2\n          ^\n");
}

TEST(ParserError, HugeNumbersAreOutOfRange) {
  EXPECT_EQ(syntaxError("LABEL (1e999)\n"),
            "t.phs:1:8: error: number '1e999' is out of range\nLABEL (1e999)\n       ^\n");
}

TEST(ParserError, UnterminatedString) {
  EXPECT_EQ(syntaxError("TEXT ((0, 0), \"abc\n"),
            "t.phs:1:15: error: unterminated string: '\"' has no closing '\"' on the same line\n"
            "TEXT ((0, 0), \"abc\n"
            "              ^\n");
}

TEST(ParserError, UnknownEscape) {
  EXPECT_EQ(syntaxError("TEXT ((0, 0), \"a\\qb\")\n"),
            "t.phs:1:17: error: unknown string escape '\\q'\nTEXT ((0, 0), \"a\\qb\")\n                ^\n");
}

TEST(ParserError, NestingIsBounded) {
  const std::string deep = "LABEL " + std::string(100000, '(');
  EXPECT_EQ(syntaxError(deep).substr(0, 49), "t.phs:1:207: error: nesting deeper than 200 level");
}

TEST(ParserError, MatrixNeedsClosingBracket) {
  EXPECT_EQ(syntaxError("MATRIX M = [1 2 3\n"),
            "t.phs:2:1: error: expected ']' to close the matrix, found end of file\n\n^\n");
}

TEST(ParserError, OversizedProgramIsRejectedBeforeLexing) {
  const SourceFile file{"big.phs", std::string(maxSourceBytes + 1, ' ')};
  try {
    parse(file);
    FAIL() << "expected an error";
  } catch (const ScriptError& e) {
    EXPECT_EQ(e.message(), "program is larger than the limit of 64 MiB");
    EXPECT_EQ(e.line(), 1);
  }
}

TEST(ParserError, LongLinesAreCutAroundTheColumn) {
  const std::string text = std::string(1000, ' ') + "$" + std::string(1000, ' ') + "\n";
  const std::string d = syntaxError(text);
  EXPECT_EQ(d.substr(0, d.find('\n')), "t.phs:1:1001: error: unexpected character '$'");
  const std::string quoted = d.substr(d.find('\n') + 1);
  EXPECT_LT(quoted.size(), 600u);
  EXPECT_EQ(quoted.substr(0, 3), "...");
}

TEST(Parser, AByteOrderMarkAndCrlfLineEndsAreAccepted) {
  const SourceFile file{"t.phs", "\xEF\xBB\xBFOPEN STRUCTURE (1)\r\nLABEL (2) // two\r\nCLOSE STRUCTURE\r\n"};
  const Program p = parsed(file);
  ASSERT_EQ(p.statements.size(), 3u);
  EXPECT_EQ(p.statements[0].name, "OPEN STRUCTURE");
  EXPECT_EQ(p.statements[0].where.column, 1);
  EXPECT_EQ(p.statements[1].where.line, 2);
  // Diagnostics quote the line without the mark and without the carriage return.
  EXPECT_EQ(syntaxError("\xEF\xBB\xBFLABEL (1 2)\r\n"),
            "t.phs:1:10: error: expected ',' or ')' in the argument list, found number '2'\n"
            "LABEL (1 2)\n         ^\n");
}

TEST(Parser, AHugeTokenIsQuotedShortInTheMessageAndTheLine) {
  const std::string word(10'000'000, 'x');
  const std::string error = syntaxError("LABEL (1 " + word + ")\n");
  EXPECT_LT(error.size(), 600u) << error.substr(0, 600);
  EXPECT_NE(error.find("found '" + std::string(40, 'x') + "...'"), std::string::npos) << error.substr(0, 600);
  const std::string number(5'000'000, '7');
  EXPECT_LT(syntaxError("LABEL (1 " + number + ")\n").size(), 600u);
}
