#include "reference/hard_sphere_theory.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace granular::reference {

double packing_fraction_from_number_density(double number_density) {
    return number_density * std::numbers::pi * hard_sphere_diameter * hard_sphere_diameter *
           hard_sphere_diameter / 6.0;
}

double number_density_from_packing_fraction(double packing_fraction) {
    return 6.0 * packing_fraction /
           (std::numbers::pi * hard_sphere_diameter * hard_sphere_diameter * hard_sphere_diameter);
}

double carnahan_starling_compressibility_factor(double packing_fraction) {
    const double phi = packing_fraction;
    const double one_minus_phi = 1.0 - phi;
    return (1.0 + phi + phi * phi - phi * phi * phi) / (one_minus_phi * one_minus_phi * one_minus_phi);
}

double carnahan_starling_contact_value(double packing_fraction) {
    const double phi = packing_fraction;
    const double one_minus_phi = 1.0 - phi;
    return (1.0 - 0.5 * phi) / (one_minus_phi * one_minus_phi * one_minus_phi);
}

double temperature_from_mean_square_velocity(double mean_square_velocity) {
    return hard_sphere_mass * mean_square_velocity / 3.0;
}

double carnahan_starling_pressure(double number_density, double temperature) {
    return number_density * temperature *
           carnahan_starling_compressibility_factor(packing_fraction_from_number_density(number_density));
}

double carnahan_starling_collisional_pressure(double number_density, double temperature) {
    // n T (Z - 1) written as 4 phi g(sigma) n T: no cancellation at low density.
    const double phi = packing_fraction_from_number_density(number_density);
    return 4.0 * phi * carnahan_starling_contact_value(phi) * number_density * temperature;
}

double enskog_collision_frequency(double number_density, double temperature) {
    const double phi = packing_fraction_from_number_density(number_density);
    return 4.0 * hard_sphere_diameter * hard_sphere_diameter * number_density *
           carnahan_starling_contact_value(phi) * std::sqrt(std::numbers::pi * temperature / hard_sphere_mass);
}

double enskog_collision_rate_per_volume(double number_density, double temperature) {
    return 0.5 * number_density * enskog_collision_frequency(number_density, temperature);
}

double haff_time(double restitution, double number_density, double initial_temperature) {
    const double inverse_time = (1.0 - restitution * restitution) *
                                enskog_collision_frequency(number_density, initial_temperature) / 6.0;
    if (inverse_time == 0.0) return std::numeric_limits<double>::infinity();
    return 1.0 / inverse_time;
}

double haff_temperature(double time, double restitution, double number_density, double initial_temperature) {
    const double tau = haff_time(restitution, number_density, initial_temperature);
    const double decay = 1.0 + time / tau;  // time/inf = 0 for e = 1
    return initial_temperature / (decay * decay);
}

double haff_collisions_per_particle(double time, double restitution, double number_density,
                                    double initial_temperature) {
    const double initial_frequency = enskog_collision_frequency(number_density, initial_temperature);
    const double tau = haff_time(restitution, number_density, initial_temperature);
    if (std::isinf(tau)) return initial_frequency * time;
    return initial_frequency * tau * std::log1p(time / tau);
}

}  // namespace granular::reference
