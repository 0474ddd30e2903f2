// libFuzzer target: the whole deck-to-case validation, mistflut::read_deck
// (both forms, every rule of docs/deck.md). Any input must either give cases or
// throw nml::Error (exit status 2 in mistflut); any other exception would be
// exit 3 or a crash for a bad deck, so it is a bug here. A deck that reads
// must give cases a routine can take: 2 <= N <= max_blades, per-blade arrays
// of size N, supplied coefficients of size N (NSTRIP N per strip), finite reals.
#include "deck.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

void check(bool ok)
{
    if (!ok) std::abort();
}

bool finite(const std::vector<double>& v)
{
    for (double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size > 64 * 1024) return 0;  // decks are small; keep each run fast
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const std::vector<mistflut::Case> cases = mistflut::read_deck(text, "fuzz.deck", 1);
        check(!cases.empty());
        int number = 1;
        for (const mistflut::Case& c : cases) {
            check(c.number == number++);
            check(c.nblade >= 2 && c.nblade <= mistflut::max_blades);
            const std::size_t n = static_cast<std::size_t>(c.nblade);
            check(c.gamma.size() == n && c.dpi.size() == n && c.jrat.size() == n);
            check(finite(c.gamma) && finite(c.dpi) && finite(c.jrat));
            check(std::isfinite(c.fref_hz) && c.fref_hz > 0.0);
            if (c.iaero == 2) check(c.cmeta.size() == n);
            if (c.iaero == 3 && c.iblade != 3)
                check(c.cfa.size() == n && c.cma.size() == n && c.cfq.size() == n &&
                      c.cmq.size() == n);
            if (c.iaero == 3 && c.iblade == 3) {  // supplied per strip, [j N + r - 1]
                const std::size_t js = static_cast<std::size_t>(c.nstrip) * n;
                check(c.nstrip >= 1 && c.scfa.size() == js && c.scma.size() == js &&
                      c.scfq.size() == js && c.scmq.size() == js);
            }
            if (c.imech == 3) check(c.asup.size() == n * n && finite(c.asup));
        }
    } catch (const nml::Error&) {}
    return 0;
}
