package org.mbcap.sim.study;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Objects;
import java.util.regex.Pattern;

/**
 * What rebuilds a study: its kind ({@code paper}, {@code robustness}, {@code sweep}, ...), the
 * arguments its kind needs (JSON), and a title for people ({@code paper table1 --reps 3 --seed
 * 1}). Two definitions name the same study when kind and arguments are equal.
 *
 * @param kind the study's kind: lower-case letters, digits and '-'
 * @param arguments what the kind needs to rebuild the study, as JSON
 * @param title how the study is started, for reports and messages
 */
public record StudyDefinition(String kind, ObjectNode arguments, String title) {

    private static final Pattern KIND = Pattern.compile("[a-z][a-z0-9-]*");

    /**
     * Checks the kind and keeps the arguments as they read back from JSON text (a long 1 as
     * an int 1), so a definition read from study.json equals the one it was written from.
     */
    public StudyDefinition {
        if (kind == null || !KIND.matcher(kind).matches()) {
            throw new IllegalArgumentException("a study kind is lower-case letters, digits and "
                    + "'-': " + kind);
        }
        try {
            arguments = (ObjectNode) ResultJson.parse(ResultJson.line(arguments));
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException("study arguments must be JSON: " + e, e);
        }
        Objects.requireNonNull(title, "title");
    }

    /** Tells whether {@code other} defines the same study (kind and arguments). */
    public boolean sameStudy(StudyDefinition other) {
        return kind.equals(other.kind) && arguments.equals(other.arguments);
    }

    /** Returns the arguments (a copy). */
    @Override
    public ObjectNode arguments() {
        return arguments.deepCopy();
    }
}
