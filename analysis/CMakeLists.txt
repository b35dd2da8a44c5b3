# codi_analysis: what a grown module is: its network read from the state (neurons, trees,
# links with signs and delays).
add_library(codi_analysis STATIC network.cc render.cc)
target_link_libraries(codi_analysis PUBLIC codi_format codi_rule)
codi_set_warnings(codi_analysis)
