# LAMMPS regression decks: each prints PASSED or quits non-zero.
# Structures come from aggjkr-build in a fixture test.
set(deck_data ${CMAKE_CURRENT_BINARY_DIR}/data)
add_test(NAME regression.make_data
  COMMAND sh -c "mkdir -p ${deck_data} && $<TARGET_FILE:aggjkr-build> cpe --r-agg 10 --seed 4 --out ${deck_data}/cpe10.data")
set_tests_properties(regression.make_data PROPERTIES LABELS regression FIXTURES_SETUP deck_data)

aggjkr_deck(two_grain_contact two_grain_contact.in)
aggjkr_deck(two_grain_contact_np2 two_grain_contact.in NP 2)
aggjkr_deck(wall_settle wall_settle.in)

# reference values pasted from a run of this code (LAMMPS 4Feb2025, 1 rank):
# change detectors, not physics; the deck also checks the start against the builder
set(short_vars data ${deck_data}/cpe10.data Z0 9.124
  Fb_ref 7.193871165719e-08 Ft_ref 2.156062514662e-07 Z_ref 7.176)
aggjkr_deck(single_aggregate_short single_aggregate_short.in VARS ${short_vars})
aggjkr_deck(single_aggregate_short_np2 single_aggregate_short.in NP 2 VARS ${short_vars})
set_tests_properties(regression.single_aggregate_short regression.single_aggregate_short_np2
  PROPERTIES FIXTURES_REQUIRED deck_data)

# the pile-compression example deck itself, a few hundred steps on a small pile
add_test(NAME regression.make_pile
  COMMAND sh -c "mkdir -p ${deck_data} && $<TARGET_FILE:aggjkr-build> pile --n-agg 8 --r-agg 10 --box 5 --seed 2 --out ${deck_data}/pile10.data")
set_tests_properties(regression.make_pile PROPERTIES LABELS regression FIXTURES_SETUP pile_data)
aggjkr_deck(pile_smoke pile_smoke.in NP 2 VARS data ${deck_data}/pile10.data
  example ${PROJECT_SOURCE_DIR}/examples/pile-compression/in.pile-compression)
set_tests_properties(regression.pile_smoke PROPERTIES FIXTURES_REQUIRED pile_data)
