# LAMMPS regression decks: each prints PASSED or quits non-zero.
aggjkr_deck(two_grain_contact two_grain_contact.in)
aggjkr_deck(two_grain_contact_np2 two_grain_contact.in NP 2)
