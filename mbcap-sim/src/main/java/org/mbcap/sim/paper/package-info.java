/**
 * The paper's experiments, reproduced by name ({@code mbcap-sim paper}; {@link
 * org.mbcap.sim.paper.PaperCatalogue}): the encounter figures, the fleet tables, the overhead
 * tables, the brake figure and the robustness matrix, each as a study of runs, written as CSV,
 * Markdown and one HTML report with the paper's values beside ours.
 */
package org.mbcap.sim.paper;
