# codi_format: the machine's data (grid size, cell word, genome) and its text files (spec
# section 9: genome, state dump, inject schedule), and seeded random genomes.
add_library(codi_format STATIC cell.cc random_genome.cc text_format.cc)
target_link_libraries(codi_format PUBLIC codi_common)
codi_set_warnings(codi_format)
