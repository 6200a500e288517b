package org.mbcap.protocol;

import java.util.List;
import java.util.Objects;

/**
 * What one step of a {@link CollisionRules} returns: the next state, and what the node must
 * do, in order. If an {@link Effect.Attempt}'s command is refused, the node takes its {@code
 * ifRefused} state instead and drops the effects after it, as a transition whose command the
 * copter refused is not taken.
 *
 * @param next the state once every command was handed over
 * @param effects events to report and commands to hand the copter, in order
 */
public record Step(DetectorState next, List<Effect> effects) {

    /** Checks the parts are present and copies the effects. */
    public Step {
        Objects.requireNonNull(next, "next");
        effects = List.copyOf(effects);
    }

    /** Returns a step that changes nothing and does nothing. */
    public static Step unchanged(DetectorState state) {
        return new Step(state, List.of());
    }

    /** Something a step asks of the node. */
    public sealed interface Effect {

        /** Report {@code event} to the node's listener. */
        record Report(ProtocolEvent event) implements Effect {
        }

        /**
         * Hand {@code command} to the copter and report it as {@code label}, whether or not
         * the copter accepts it (a later cycle watches for its effect).
         */
        record Order(CopterCommand command, String label) implements Effect {
        }

        /**
         * Hand {@code command} to the copter and report it as {@code label}; if the copter
         * refuses it, the state is {@code ifRefused} and the effects after this one are not.
         */
        record Attempt(CopterCommand command, String label, DetectorState ifRefused)
                implements Effect {
        }
    }
}
