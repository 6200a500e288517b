/**
 * Structured logs: the JSON-lines event log shared by the simulator and the deployment jar.
 */
package org.mbcap.log;
