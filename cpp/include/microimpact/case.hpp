// A case: the data and options of MODEL.md section 1, validated. Read from a flat TOML file
// (cases/*.toml or any file a user writes the same way); absent names take their defaults.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace microimpact {

// Bad input from a user: the message names the file and the key. The command line maps it
// to exit status 2.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class AdhesionLaw { tomas, plastic_core };

struct Case {
    double radius = 0.6e-6;             // R [m]
    double mass = 1.8e-15;              // m [kg]
    double young = 75e9;                // E1 [Pa]
    double poisson = 0.17;              // nu1
    double substrate_young = 75e9;      // E2 [Pa], defaults to the particle's value
    double substrate_poisson = 0.17;    // nu2, defaults to the particle's value
    double a0 = 0.336e-9;               // separation at zero force [m]
    double adhesion_force = 5.0e-9;     // F_H0 [N]
    double hamaker = 3.216e-20;         // C_H [J]
    std::optional<double> yield_strength;  // p_f [Pa]; absent = purely elastic
    double damping = 0.0;               // alpha_d
    AdhesionLaw adhesion_law = AdhesionLaw::tomas;
    double tail_eps = 0.01;
    std::int64_t n_hertz = 2000;
    std::int64_t n_gap = 20;
    std::int64_t max_steps = 100000000;
    double v_min = 0.01;                // sweep grid [m/s]
    double v_max = 50.0;
    std::int64_t n_points = 120;
    std::optional<double> v0;           // trajectory cases: the impact velocity [m/s]
};

// Parse and validate TOML text; `source` names the file in messages. Throws InputError.
Case parse_case(std::string_view toml_text, const std::string& source);

// Read and validate a case file. Throws InputError (unreadable file, bad TOML, unknown key,
// wrong type, bad value), the message naming the file and the key.
Case read_case_file(const std::string& path);

// The validation rules of MODEL.md section 1 and docs/model.md, shared by both readers.
// Throws InputError naming `source` and the key.
void validate_case(const Case& c, const std::string& source);

std::string_view to_string(AdhesionLaw law);


}  // namespace microimpact
