# The graph module's optional features (docs/footprint.md, "Leaving features out"). Each is ON by
# default; a build with one OFF leaves its code out of the image, and build_graph refuses the
# parameters that ask for it with status::unsupported (never a different graph). Sets
# topogrid_graph_feature_definitions, the graph module's compile definitions
# TOPOGRID_GRAPH_<NAME>=0/1 (its sources hold every feature when they are not defined).
option(TOPOGRID_GRAPH_ROBOT_LEAVES "leaf_rule::robot, step 10's dead-end and fragment rules (OFF: leaf_rule::paper only)" ON)
option(TOPOGRID_GRAPH_MERGE "graph_params::merge_degree2, step 10's merging of degree-2 chains (OFF: merge_degree2 = false only)" ON)
option(TOPOGRID_GRAPH_LOOPS "Step 9's loops kept as cycles (OFF: graph_params::loop_min_chain = graph_no_loops only, every loop pruned as in the paper)" ON)
option(TOPOGRID_GRAPH_EDGE_LIST "Step 6's list of the edge pixels, which steps 7-9 visit instead of scanning the skeleton's box (OFF: the scans, same graph)" ON)

set(topogrid_graph_features ROBOT_LEAVES MERGE LOOPS EDGE_LIST)
topogrid_switch_definitions(topogrid_graph_feature_definitions TOPOGRID_GRAPH_ ${topogrid_graph_features})
message(STATUS "topogrid graph features: ${topogrid_graph_feature_definitions}")
