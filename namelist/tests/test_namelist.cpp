// Unit tests of the NAMELIST reader. Each expected value names its source:
// the Fortran 2008 standard (list-directed and namelist input, 10.10-10.11)
// or gfortran 12's READ(NML=), observed with tests/nml_canon.f90.
#include "namelist.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using nml::Type;

const nml::GroupSpec& spec()
{
    static const nml::GroupSpec s{"CASE",
                                  {{"NBLADE", Type::Integer, {}},
                                   {"X", Type::Real, {}},
                                   {"GAMMA", Type::Real, {10}},
                                   {"IA", Type::Integer, {4}},
                                   {"ASUP", Type::Real, {3, 3}},
                                   {"Z", Type::Complex, {}},
                                   {"CMETA", Type::Complex, {3}},
                                   {"L", Type::Logical, {}},
                                   {"LA", Type::Logical, {3}},
                                   {"TMAX", Type::Real, {}},
                                   {"SWEEP", Type::Character, {}}}};
    return s;
}

nml::Group read(const std::string& text, std::size_t* next = nullptr, std::size_t first = 0)
{
    return nml::read_group(nml::split_lines(text), first, spec(), "t.nml", next);
}

// The what() of the error the text raises, or "" when it reads cleanly.
std::string error_of(const std::string& text)
{
    try {
        read(text);
    } catch (const nml::Error& e) {
        return e.what();
    }
    return "";
}

const nml::Value& val(const nml::Group& g, const char* name, std::size_t k = 0)
{
    const nml::Variable* v = g.find(name);
    if (!v || !v->elem.at(k)) throw std::runtime_error(std::string(name) + " not assigned");
    return *v->elem[k];
}

bool assigned(const nml::Group& g, const char* name, std::size_t k = 0)
{
    const nml::Variable* v = g.find(name);
    return v && v->elem.at(k).has_value();
}

// ---- group delimiters ----

// Expected: '&NAME ... /' is the Fortran 90 form (F2008 10.11.3.1).
TEST(NamelistGroup, AmpersandSlash)
{
    std::size_t next = 0;
    nml::Group g = read("title\n &CASE NBLADE=12 /\nmore\n", &next);
    EXPECT_EQ(val(g, "NBLADE").i, 12);
    EXPECT_EQ(g.begin.line, 2);
    EXPECT_EQ(g.begin.col, 2);
    EXPECT_EQ(g.end.col, 18);
    EXPECT_EQ(next, 2u);
}

// Expected: '$NAME ... $END' (Fortran 77 extension) and '&END' are accepted by
// gfortran, in any mix and letter case.
TEST(NamelistGroup, DollarEndForms)
{
    EXPECT_EQ(val(read(" $CASE NBLADE=3 $END\n"), "NBLADE").i, 3);
    EXPECT_EQ(val(read(" $case nblade=4 &end\n"), "NBLADE").i, 4);
    EXPECT_EQ(val(read(" &Case NBlade=5\n &End\n"), "NBLADE").i, 5);
}

// Expected: text outside a group, and other groups, are skipped, as a
// gfortran READ(NML=) skips them; a longer name (&CASEX) is another group.
TEST(NamelistGroup, SkipsOtherText)
{
    nml::Group g = read("junk x=1\n&OTHER X=5 /\n&CASEX X=6 /\n&CASE X=7 /\n");
    EXPECT_EQ(val(g, "X").r, 7.0);
}

// Expected: reading starts at first_line, so consecutive groups are read in
// turn; *next_line is the line after the terminator.
TEST(NamelistGroup, ReadsFromFirstLine)
{
    std::string text = "&CASE X=1 /\n&CASE X=2\n/\n";
    std::size_t next = 0;
    EXPECT_EQ(val(read(text, &next), "X").r, 1.0);
    EXPECT_EQ(next, 1u);
    EXPECT_EQ(val(read(text, &next, next), "X").r, 2.0);
    EXPECT_EQ(next, 3u);
}

// Expected: end of file before '/' is an error in gfortran ("End of file").
TEST(NamelistGroup, UnterminatedGroup)
{
    EXPECT_EQ(error_of("\n&CASE X=1\n"),
              "t.nml:2:1: error: group &CASE is not terminated: expected '/' or '&END' before "
              "the end of the file");
}

// Expected: no group at all is gfortran's "End of file" error.
TEST(NamelistGroup, NoGroup)
{
    EXPECT_EQ(error_of("&OTHER X=1 /\n"),
              "t.nml:1: error: no &CASE group found (expected '&CASE' or '$CASE' from this "
              "line on)");
}

// Expected: gfortran rejects a group ended by another group's start or a lone '$'.
TEST(NamelistGroup, BadTerminator)
{
    EXPECT_EQ(error_of("&CASE X=1, &OTHER /"),
              "t.nml:1:12: error: group &CASE is not terminated: expected '/' or '&END', found "
              "'&OTHER'");
    EXPECT_NE(error_of("&CASE X=1 $\n"), "");
}

// ---- names, separators, comments ----

// Expected: names are case-insensitive (F2008 10.11.3.2: upper and lower case
// letters are equivalent); '!' starts a comment (10.11.3.6).
TEST(NamelistSyntax, CaseAndComments)
{
    nml::Group g = read("&case ! c\n nBlade = 2 ! c\n! whole line\n x=1.5, sweep='a!b' /\n");
    EXPECT_EQ(val(g, "NBLADE").i, 2);
    EXPECT_EQ(val(g, "X").r, 1.5);
    EXPECT_EQ(val(g, "SWEEP").s, "a!b");
}

// Expected: commas, blanks and line ends all separate values (10.10.2).
TEST(NamelistSyntax, Separators)
{
    nml::Group g = read("&CASE GAMMA=1 2,3\n 4 , 5 /");
    for (int k = 0; k < 5; ++k) EXPECT_EQ(val(g, "GAMMA", k).r, k + 1.0);
    EXPECT_FALSE(assigned(g, "GAMMA", 5));
}

// Expected: gfortran reports "Cannot match namelist object name" for an
// unknown name; we name the variable and the group.
TEST(NamelistSyntax, UnknownName)
{
    EXPECT_EQ(error_of("&CASE NBLADE=2,\n  FOO=1 /"),
              "t.nml:2:3: error: unknown variable 'FOO' in group &CASE; allowed NBLADE X GAMMA "
              "IA ASUP Z CMETA L LA TMAX SWEEP");
}

// Expected: a name one edit from a declared one is named with it: GAMA is one
// deletion from GAMMA, TMXA one swap of neighbours from TMAX, NBLADES one
// insertion from NBLADE (optimal string alignment distance 1 each).
TEST(NamelistSyntax, UnknownNameNearest)
{
    EXPECT_EQ(error_of("&CASE GAMA=1 /"),
              "t.nml:1:7: error: unknown variable 'GAMA' in group &CASE; did you mean GAMMA?");
    EXPECT_EQ(error_of("&CASE TMXA=1 /"),
              "t.nml:1:7: error: unknown variable 'TMXA' in group &CASE; did you mean TMAX?");
    EXPECT_EQ(error_of("&CASE NBLADES=1 /"),
              "t.nml:1:7: error: unknown variable 'NBLADES' in group &CASE; did you mean NBLADE?");
    // Two letters: no suggestion (2 * distance must stay below the length).
    EXPECT_EQ(nml::nearest_name("XX", {"X", "L"}), "");
    EXPECT_EQ(nml::nearest_name("STAGER", {"SOVERC", "STAGGR", "MACH"}), "STAGGR");
}

// Expected: with a list for recovered errors, an unknown name (with
// subscript, string, complex and repeat values) is stored there and skipped,
// and the names after it are read as without it.
TEST(NamelistSyntax, UnknownNameRecovered)
{
    std::vector<nml::Error> recovered;
    const nml::Group g = nml::read_group(
        nml::split_lines("&CASE NBLADE=3, FOO(2)='a/b', (1,2), 3*4.,\n BAR=1 X=2.5 /"), 0, spec(),
        "t.nml", nullptr, &recovered);
    ASSERT_EQ(recovered.size(), 2u);
    EXPECT_EQ(recovered[0].pos.col, 17);
    EXPECT_EQ(recovered[1].pos.line, 2);
    EXPECT_EQ(val(g, "NBLADE").i, 3);
    EXPECT_EQ(val(g, "X").r, 2.5);
}

// Expected: "X = 0,7" for a real scalar is a decimal comma (gfortran reads
// 0 and then fails on a second value); named at the first digit.
TEST(NamelistSyntax, DecimalComma)
{
    EXPECT_EQ(error_of("&CASE X = 0,7 /"),
              "t.nml:1:11: error: 'X = 0,7' has a decimal comma; allowed a decimal point: X = 0.7");
    EXPECT_EQ(error_of("&CASE X = 0, 7 /").find("decimal comma"), std::string::npos);
}

// Expected: an assignment of the whole array records how many values it gave
// (null values and repeat counts included); a subscripted one records none.
TEST(NamelistValues, ListCounts)
{
    const nml::Group g = read("&CASE GAMMA = 1., , 3*2., IA(2) = 5, 6 /");
    const nml::Variable* gamma = g.find("GAMMA");
    ASSERT_NE(gamma, nullptr);
    ASSERT_EQ(gamma->lists.size(), 1u);
    EXPECT_EQ(gamma->lists[0].count, 5u);
    EXPECT_EQ(gamma->lists[0].pos.col, 7);
    EXPECT_TRUE(g.find("IA")->lists.empty());
}

// Expected: gfortran: "Equal sign must follow namelist object name".
TEST(NamelistSyntax, MissingEquals)
{
    EXPECT_EQ(error_of("&CASE NBLADE 5 /"),
              "t.nml:1:14: error: expected '=' after 'NBLADE', found '5'");
    EXPECT_NE(error_of("&CASE GAMMA (2)=1 /"), "");  // gfortran: no blank before '('
}

// Expected: a name given twice: the later assignment wins (values are
// transferred in order, 10.11.3.3); elements not named again keep theirs.
TEST(NamelistSyntax, LastAssignmentWins)
{
    nml::Group g = read("&CASE X=1 GAMMA=1,2,3 X=2 GAMMA(2)=20 GAMMA=,,30 /");
    EXPECT_EQ(val(g, "X").r, 2.0);
    EXPECT_EQ(val(g, "GAMMA", 0).r, 1.0);
    EXPECT_EQ(val(g, "GAMMA", 1).r, 20.0);
    EXPECT_EQ(val(g, "GAMMA", 2).r, 30.0);
    EXPECT_EQ(g.find("X")->pos.col, 23);  // the last assignment's name
    ASSERT_EQ(g.vars.size(), 2u);         // in order of first appearance
    EXPECT_EQ(g.vars[0].spec->name, "X");
}

// ---- repeat counts and null values ----

// Expected: r*c is r copies of c, r* is r null values (10.10.3.1, 10.10.3.4).
TEST(NamelistValues, RepeatCounts)
{
    nml::Group g = read("&CASE GAMMA=3*0.5, 2*, 7 /");
    for (int k = 0; k < 3; ++k) EXPECT_EQ(val(g, "GAMMA", k).r, 0.5);
    EXPECT_FALSE(assigned(g, "GAMMA", 3));
    EXPECT_FALSE(assigned(g, "GAMMA", 4));
    EXPECT_EQ(val(g, "GAMMA", 5).r, 7.0);
}

// Expected: ',,' and a comma right after '=' are null values: the element
// keeps its value (10.10.3.4).
TEST(NamelistValues, NullValues)
{
    nml::Group g = read("&CASE GAMMA=,2,,4 X=, /");
    EXPECT_FALSE(assigned(g, "GAMMA", 0));
    EXPECT_EQ(val(g, "GAMMA", 1).r, 2.0);
    EXPECT_FALSE(assigned(g, "GAMMA", 2));
    EXPECT_EQ(val(g, "GAMMA", 3).r, 4.0);
    EXPECT_FALSE(assigned(g, "X"));
}

// Expected: gfortran "Zero repeat count" and "Repeat count too large".
TEST(NamelistValues, BadRepeatCounts)
{
    EXPECT_EQ(error_of("&CASE GAMMA=0*1 /"), "t.nml:1:13: error: zero repeat count in '0*'");
    EXPECT_EQ(
        error_of("&CASE IA=5*1 /"),
        "t.nml:1:10: error: repeat count 5 is too large for 'IA': it takes 4 value(s), 4 left");
    EXPECT_NE(error_of("&CASE X=2* /"), "");
}

// ---- arrays ----

// Expected: fewer values than elements leave the rest unchanged (10.11.3.3).
TEST(NamelistArrays, WholeArrayFewerValues)
{
    nml::Group g = read("&CASE IA=7,8 /");
    EXPECT_EQ(val(g, "IA", 1).i, 8);
    EXPECT_FALSE(assigned(g, "IA", 2));
}

// Expected: gfortran "Cannot match namelist object name" for the extra value.
TEST(NamelistArrays, TooManyValues)
{
    EXPECT_EQ(error_of("&CASE IA=1 2 3 4 5 /"),
              "t.nml:1:18: error: too many values for 'IA': it takes 4 value(s), 0 left");
    EXPECT_NE(error_of("&CASE X=1 2 /"), "");
}

// Expected: gfortran fills on from an element: IA(2)=1,2,3 sets IA(2..4).
TEST(NamelistArrays, ElementFill)
{
    nml::Group g = read("&CASE IA(2)=1,2,3 /");
    EXPECT_FALSE(assigned(g, "IA", 0));
    EXPECT_EQ(val(g, "IA", 3).i, 3);
    EXPECT_NE(error_of("&CASE IA(3)=1,2,3 /"), "");
}

// Expected: sections lo:hi:stride in subscript order, negative strides too
// (F2008 6.5.3.3); an omitted bound is the declared one.
TEST(NamelistArrays, Sections)
{
    nml::Group g = read("&CASE GAMMA(2:4)=1,2,3 IA(4:1:-2)=7,8 /");
    EXPECT_EQ(val(g, "GAMMA", 1).r, 1.0);
    EXPECT_EQ(val(g, "GAMMA", 3).r, 3.0);
    EXPECT_FALSE(assigned(g, "GAMMA", 4));
    EXPECT_EQ(val(g, "IA", 3).i, 7);
    EXPECT_EQ(val(g, "IA", 1).i, 8);
    nml::Group h = read("&CASE GAMMA(9:)=9,10 ASUP(:,2)=4,5,6 /");
    EXPECT_EQ(val(h, "GAMMA", 9).r, 10.0);
    EXPECT_EQ(val(h, "ASUP", 5).r, 6.0);  // ASUP(3,2), column-major 3+2
}

// Expected: a whole 2-D array takes values in column-major order (9.5.3.2).
TEST(NamelistArrays, TwoDimensionalColumnMajor)
{
    nml::Group g = read("&CASE ASUP=1,2,3,4 ASUP(2,3)=23 /");
    EXPECT_EQ(val(g, "ASUP", 0).r, 1.0);
    EXPECT_EQ(val(g, "ASUP", 3).r, 4.0);   // ASUP(1,2)
    EXPECT_EQ(val(g, "ASUP", 7).r, 23.0);  // ASUP(2,3)
}

// Expected: gfortran 12 continues from an element of a 2-D array over the
// section from it to the upper bounds: ASUP(2,2)=1,2,3 sets (2,2),(3,2),(2,3)
// (observed; not the storage sequence, which would give (1,3) third).
TEST(NamelistArrays, TwoDimensionalElementFillAsGfortran)
{
    nml::Group g = read("&CASE ASUP(2,2)=1,2,3 /");
    EXPECT_EQ(val(g, "ASUP", 4).r, 1.0);
    EXPECT_EQ(val(g, "ASUP", 5).r, 2.0);
    EXPECT_EQ(val(g, "ASUP", 7).r, 3.0);
    EXPECT_FALSE(assigned(g, "ASUP", 6));
}

// Expected: a caller that words its own bounds (GroupSpec::outside_bounds) is given the
// variable, the dimension (from 0) and the subscript, at the subscript's column, for a
// subscript below or above the declared bounds, a section's bound included; the error still
// ends the group, as gfortran's "Index out of range" does.
TEST(NamelistArrays, CallerWordsSubscriptsOutsideTheBounds)
{
    nml::GroupSpec s = spec();
    s.outside_bounds = [](const nml::VarSpec& var, std::size_t d, long long x) {
        return var.name + " dimension " + std::to_string(d) + " subscript " + std::to_string(x);
    };
    auto error = [&](const std::string& text) {
        try {
            nml::read_group(nml::split_lines(text), 0, s, "t.nml", nullptr);
        } catch (const nml::Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error("&CASE GAMMA(0)=1 /"), "t.nml:1:13: error: GAMMA dimension 0 subscript 0");
    EXPECT_EQ(error("&CASE ASUP(2,-1)=1 /"), "t.nml:1:14: error: ASUP dimension 1 subscript -1");
    EXPECT_EQ(error("&CASE GAMMA(9:11)=2*1 /"),
              "t.nml:1:15: error: GAMMA dimension 0 subscript 11");
    EXPECT_EQ(error("&CASE GAMMA(10)=1 /"), "");  // inside the bounds: no call
}

// Expected: gfortran "Index 1 out of range", "Bad number of index fields",
// "Qualifier for a scalar", "Bad range", "Null index field".
TEST(NamelistArrays, SubscriptErrors)
{
    EXPECT_EQ(error_of("&CASE GAMMA(11)=1 /"),
              "t.nml:1:13: error: subscript 11 of 'GAMMA' is outside its bounds 1:10; allowed 1 <= "
              "subscript <= 10");
    EXPECT_EQ(error_of("&CASE ASUP(1, 0)=1 /"),
              "t.nml:1:15: error: subscript 0 of 'ASUP' is outside its bounds 1:3; allowed 1 <= "
              "subscript <= 3");
    EXPECT_EQ(error_of("&CASE ASUP(1)=1 /"),
              "t.nml:1:11: error: 'ASUP' has 2 dimension(s) but 1 subscript(s) were given");
    EXPECT_EQ(error_of("&CASE X(1)=1 /"),
              "t.nml:1:8: error: 'X' is a scalar and takes no subscript");
    EXPECT_NE(error_of("&CASE GAMMA(5:3)=1 /"), "");
    EXPECT_NE(error_of("&CASE GAMMA(1:3:0)=1 /"), "");
    EXPECT_NE(error_of("&CASE GAMMA()=1 /"), "");
    EXPECT_EQ(
        error_of("&CASE GAMMA(2=1 /"),
        "t.nml:1:12: error: unbalanced parentheses: the subscript of 'GAMMA' is not closed by ')'");
    EXPECT_EQ(error_of("&CASE GAMMA(2))=1 /"),
              "t.nml:1:15: error: unbalanced parentheses: ')' without '('");
}

// ---- value types ----

// Expected: real input forms of 10.7.2.3.2 (D exponent, exponent without a
// letter, no digits before or after the point), integers for reals.
TEST(NamelistTypes, RealForms)
{
    nml::Group g = read("&CASE GAMMA=1.5D-03, 1.5E-3, .5, 1., 1.5+3, 1.5-3, -2, +.5e1 X=3 /");
    const double want[] = {1.5e-3, 1.5e-3, 0.5, 1.0, 1500.0, 1.5e-3, -2.0, 5.0};
    for (int k = 0; k < 8; ++k) EXPECT_EQ(val(g, "GAMMA", k).r, want[k]) << k;
    EXPECT_EQ(val(g, "X").r, 3.0);
    EXPECT_EQ(val(g, "X").type, Type::Real);
}

// Expected: conversions are correctly rounded, as gfortran's (strtod); 0.1
// is the double nearest 1/10 and 1D-400 underflows to 0.
TEST(NamelistTypes, RealRounding)
{
    nml::Group g = read("&CASE GAMMA=0.1 9007199254740993 1d-400 /");
    EXPECT_EQ(val(g, "GAMMA", 0).r, 0.1);
    EXPECT_EQ(val(g, "GAMMA", 1).r, 9007199254740992.0);  // ties to even
    EXPECT_EQ(val(g, "GAMMA", 2).r, 0.0);
}

// Expected: gfortran "Bad real number" / "Cannot match namelist object name".
TEST(NamelistTypes, MalformedReals)
{
    EXPECT_EQ(error_of("&CASE X=1.5.5 /"),
              "t.nml:1:9: error: expected a real value for 'X', found the malformed number "
              "'1.5.5' (forms: 2, -1.5, .5, 1., 1.5E-3, 1.5D-3, 1.5-3)");
    EXPECT_EQ(error_of("&CASE X=abc /"),
              "t.nml:1:9: error: expected a real value for 'X', found 'abc'");
    EXPECT_NE(error_of("&CASE X=1.5e /"), "");
    EXPECT_NE(error_of("&CASE X=1e400 /"), "");  // gfortran gives Infinity: we refuse
    EXPECT_NE(error_of("&CASE X=1.5q0 /"), "");  // gfortran accepts Q: we refuse
}

// Expected: gfortran "Bad data for namelist object" for a real, and
// "Integer overflow" beyond a default (32-bit) INTEGER.
TEST(NamelistTypes, Integers)
{
    EXPECT_EQ(val(read("&CASE NBLADE=+0012 /"), "NBLADE").i, 12);
    EXPECT_EQ(val(read("&CASE NBLADE=-2147483648 /"), "NBLADE").i, -2147483648LL);
    EXPECT_EQ(
        error_of("&CASE NBLADE=12.0 /"),
        "t.nml:1:14: error: expected an integer value for 'NBLADE', found the real number '12.0'");
    EXPECT_NE(error_of("&CASE NBLADE=2147483648 /"), "");
}

// Expected: complex constants (re,im) with blanks and line ends around the
// parts (10.10.3.2); repeat counts apply.
TEST(NamelistTypes, Complex)
{
    nml::Group g = read("&CASE Z=( 1.5 ,\n -2 ) CMETA=2*(1d0,.5) /");
    EXPECT_EQ(val(g, "Z").z, std::complex<double>(1.5, -2.0));
    EXPECT_EQ(val(g, "CMETA", 1).z, std::complex<double>(1.0, 0.5));
    EXPECT_FALSE(assigned(g, "CMETA", 2));
}

// Expected: gfortran rejects (1,2,3), (1 2), (1,2)) and a real for a complex;
// it accepts "(1,2" unclosed, which we refuse as unbalanced.
TEST(NamelistTypes, ComplexErrors)
{
    EXPECT_NE(error_of("&CASE Z=(1,2,3) /"), "");
    EXPECT_NE(error_of("&CASE Z=(1 2) /"), "");
    EXPECT_EQ(error_of("&CASE Z=(1,2)) /"),
              "t.nml:1:14: error: unbalanced parentheses: ')' without '('");
    EXPECT_EQ(error_of("&CASE Z=(1,2 /"),
              "t.nml:1:9: error: unbalanced parentheses: the complex value for 'Z' opened here is "
              "not closed by ')'");
    EXPECT_EQ(error_of("&CASE Z=1.5 /"),
              "t.nml:1:9: error: expected a complex value for 'Z' (re,im), found '1.5'");
    EXPECT_NE(error_of("&CASE X=(1,2) /"), "");
}

// Expected: logical forms [.]T... and [.]F... (10.7.3.3); a word followed by
// '=' is the next name, not a value (10.11.3.3, gfortran looks ahead too).
TEST(NamelistTypes, Logicals)
{
    nml::Group g = read("&CASE LA=.TRUE., F, .t L=.false. /");
    EXPECT_TRUE(val(g, "LA", 0).l);
    EXPECT_FALSE(val(g, "LA", 1).l);
    EXPECT_TRUE(val(g, "LA", 2).l);
    EXPECT_FALSE(val(g, "L").l);
    nml::Group h = read("&CASE L=T TMAX=2 LA=F, T /");
    EXPECT_TRUE(val(h, "L").l);
    EXPECT_EQ(val(h, "TMAX").r, 2.0);
    EXPECT_NE(error_of("&CASE L=1 /"), "");
    EXPECT_NE(error_of("&CASE L=.X. /"), "");
}

// Expected: delimited strings with doubled delimiters (10.10.3.3); a string
// may continue on the next line, the line end not included (gfortran).
TEST(NamelistTypes, Strings)
{
    EXPECT_EQ(val(read("&CASE SWEEP='it''s' /"), "SWEEP").s, "it's");
    EXPECT_EQ(val(read("&CASE SWEEP=\"say \"\"hi\"\"\" /"), "SWEEP").s, "say \"hi\"");
    EXPECT_EQ(val(read("&CASE SWEEP='RF\nREQ' /"), "SWEEP").s, "RFREQ");
    EXPECT_EQ(val(read("&CASE SWEEP='a/b,c' /"), "SWEEP").s, "a/b,c");
    EXPECT_EQ(error_of("&CASE SWEEP='abc /"),
              "t.nml:1:13: error: unterminated string: expected a closing '");
}

// Expected: the value's type must match the variable's (gfortran "Bad data").
// Unquoted strings are refused: NAMELIST character input must be delimited
// (10.11.3.3); gfortran accepts some unquoted strings as an extension.
TEST(NamelistTypes, WrongType)
{
    EXPECT_EQ(error_of("&CASE X='1.0' /"),
              "t.nml:1:9: error: expected a real value for 'X', found a string");
    EXPECT_EQ(error_of("&CASE SWEEP=RFREQ /"),
              "t.nml:1:13: error: expected a character value for 'SWEEP' (a string in quotes), "
              "found 'RFREQ'");
    EXPECT_NE(error_of("&CASE NBLADE='5' /"), "");
    EXPECT_NE(error_of("&CASE L='T' /"), "");
}

// Expected: Value::pos is where the value's text begins (API contract).
TEST(NamelistTypes, ValuePositions)
{
    nml::Group g = read("&CASE\n  GAMMA = 1.0,  2*3.0 /");
    EXPECT_EQ(val(g, "GAMMA", 0).pos.line, 2);
    EXPECT_EQ(val(g, "GAMMA", 0).pos.col, 11);
    EXPECT_EQ(val(g, "GAMMA", 2).pos.col, 19);  // after the repeat count "2*"
}

// ---- helpers ----

// Expected: LF and CRLF line ends; no empty line after a final LF.
TEST(NamelistHelpers, SplitLines)
{
    EXPECT_EQ(nml::split_lines("a\r\nb\nc"), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(nml::split_lines("a\n"), (std::vector<std::string>{"a"}));
    EXPECT_TRUE(nml::split_lines("").empty());
}

// Expected: the real input forms of 10.7.2.3.2; Q exponents, INF and NAN are
// refused by design (header contract), as is anything with trailing text.
TEST(NamelistHelpers, ParseFortranReal)
{
    EXPECT_EQ(*nml::parse_fortran_real("1.5D-03"), 1.5e-3);
    EXPECT_EQ(*nml::parse_fortran_real("1.5+3"), 1500.0);
    EXPECT_EQ(*nml::parse_fortran_real("-2"), -2.0);
    EXPECT_EQ(*nml::parse_fortran_real(".5"), 0.5);
    EXPECT_FALSE(nml::parse_fortran_real("1.5q0"));
    EXPECT_FALSE(nml::parse_fortran_real("inf"));
    EXPECT_FALSE(nml::parse_fortran_real("."));
    EXPECT_FALSE(nml::parse_fortran_real("1.5 "));
    EXPECT_FALSE(nml::parse_fortran_real("1e999"));
}

// Expected: the header's formats "FILE:LINE:COL" and "FILE:LINE" for col 0.
TEST(NamelistHelpers, ErrorFormat)
{
    nml::Error e(nml::Pos{"d.nml", 3, 7}, "bad");
    EXPECT_STREQ(e.what(), "d.nml:3:7: error: bad");
    EXPECT_EQ(e.message, "bad");
    EXPECT_EQ(nml::format_pos(nml::Pos{"d.nml", 3, 0}), "d.nml:3");
    EXPECT_STREQ(nml::type_name(Type::Complex), "complex");
}

}  // namespace
