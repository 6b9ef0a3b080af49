// Turns a chromosome into a keepaway policy file (policies/FORMAT.md) through keepaway_agent/policy_file.hpp.
#pragma once

#include <filesystem>

#include "keepaway_agent/policy_file.hpp"
#include "trainer/genome.hpp"

namespace trainer {

/// Input scaling the trainer writes: distances x 1/10 per metre, angles x 1/90 per degree, no offset, so every
/// input is of order 1 like the genes.
keepaway::InputScaling trainer_input_scaling(const GenomeLayout& layout);

/// The policy a genome encodes (layout in genome.hpp; tanh hidden units, linear outputs, zero biases unless
/// evolved). Throws std::invalid_argument when the genome's length does not match the layout.
keepaway::PolicyFile genome_to_policy(const GenomeLayout& layout, const Genome& genome,
                                      keepaway::Provenance provenance = {});

/// The genome of a policy written by genome_to_policy (for seeding runs); throws std::invalid_argument on shape.
Genome policy_to_genome(const GenomeLayout& layout, const keepaway::PolicyFile& policy);

/// Writes genome_to_policy(layout, genome) to `path` (atomically); throws keepaway::PolicyFileError.
void write_genome_policy(const GenomeLayout& layout, const Genome& genome, const std::filesystem::path& path,
                         keepaway::Provenance provenance = {});

}  // namespace trainer
