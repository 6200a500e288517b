/**
 * The {@code mbcap-sim} command line (picocli): one {@code Callable} class per command ({@code
 * run}, {@code bench}, {@code paper}, {@code robustness}, {@code sweep}, {@code sitl}, ...),
 * the options they share, and {@link org.mbcap.sim.cli.ExitCodes}, the one table every
 * command's help is generated from. The top layer: nothing in the simulator uses it.
 */
package org.mbcap.sim.cli;
