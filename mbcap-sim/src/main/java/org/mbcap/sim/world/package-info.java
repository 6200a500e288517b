/**
 * Ground truth that no UAV sees: {@link org.mbcap.sim.world.CollisionMonitor} watches the true
 * positions for collisions (paper Table 4's 5 m and 4 m, reference Decision 7), and {@link
 * org.mbcap.sim.world.UavSetup} is what one UAV of a run starts from.
 */
package org.mbcap.sim.world;
