// The case builder's class, shared by deck_check.cpp (the checks of every
// blade model) and deck_check_strips.cpp (IBLADE = 3). Internal to mf_deck.
#pragma once

#include "deck.hpp"
#include "deck_check_detail.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace mistflut {
namespace deck_detail {

using nml::Pos;
using nml::Type;
using nml::Value;

// A variable of the strip model (IBLADE = 3; deck_check_strips.cpp).
bool strip_variable(const std::string& name);
// The scalars and arrays IBLADE = 3 replaces by its strips (SOVERC .. AMU,
// FND; deck_check_strips.cpp): not required, and refused when given.
bool replaced_by_strips(const std::string& name);
// The variables SWEEP can name for IAERO, NMC and the blade model (strips:
// IBLADE = 3; deck_check.cpp).
std::vector<std::string> usable_sweeps(int iaero, int nmc, bool strips);

class Builder {
public:
    explicit Builder(const CaseInput& in) : in_(in), given_bad_(in.rejected)
    {
        bad_.list = in.errors;
    }
    Case build();

private:
    const CaseInput& in_;
    Violations bad_;
    std::set<const GivenValue*> rejected_;
    std::set<std::string> given_bad_;  // names with a rejected value
    std::map<std::string, const GivenValue*> scalar_;
    std::map<std::string, std::map<int, const GivenValue*>> vec_;
    std::map<std::pair<int, int>, const GivenValue*> asup_;
    std::map<std::string, std::map<std::pair<int, int>, const GivenValue*>> mat_;  // rank 2
    IndexCounts counts_;  // NBLADE, NSTRIP, NMODE (the largest allowed when not given)
    std::set<std::string> short_list_;
    int n_ = 0;
    std::optional<long long> iaero_, imech_, nmc_, iblade_;
    std::optional<std::string> sweep_;  // "" when off; nullopt when rejected

    bool has(const std::string& name) const { return scalar_.count(name) > 0; }
    bool given(const std::string& name) const { return has(name) || given_bad_.count(name); }
    const Value& value(const std::string& name) const { return scalar_.at(name)->value; }
    double real(const std::string& name) const
    {
        return has(name) ? number(value(name)) : find_deck_variable(name)->value;
    }
    long long integer(const std::string& name) const
    {
        return has(name) ? value(name).i : static_cast<long long>(find_deck_variable(name)->value);
    }
    std::optional<long long> known(const std::string& name) const
    {
        if (given_bad_.count(name)) return std::nullopt;
        return integer(name);
    }
    Pos where_absent(const std::string& name) const
    {
        auto it = in_.absent_at.find(name);
        return it != in_.absent_at.end() ? it->second : in_.missing_at;
    }

    void check_each();
    bool check_nblade();
    void check_indices();
    void check_lists();
    void need(const std::string& name, const std::string& why);
    void need_all(const std::string& name, const std::string& why);
    void check_blades();
    bool check_frequency_or_departure(const std::string& freq, const std::string& departure);
    void read_switches();
    void check_required(bool scalars_only = false);  // scalars_only: no NBLADE to count by
    void check_no_effect();
    void check_sweep();
    void check_studies();
    void check_blade_model();
    void check_forced();
    void check_force_shape();
    // IBLADE = 3 (deck_check_strips.cpp).
    void check_strip_model();
    void check_strip_coefficients();
    std::vector<cplx> per_strip_phase(const std::string& name) const;
    void assemble_strips(Case& c);
    std::vector<double> per_index(const std::string& name, int count) const;
    std::vector<double> per_pair(const std::string& name, int first_lo, int count1,
                                 int count2) const;
    void throw_if_any();
    const GivenValue* first_of(const std::string& name) const;
    // A scalar's value, else the first element given of an array (rank 1 or 2).
    const GivenValue* first_given(const std::string& name) const;
    void assemble_blades(Case& c);
    void assemble_studies(Case& c);
    Case assemble();
};

}  // namespace deck_detail
}  // namespace mistflut
