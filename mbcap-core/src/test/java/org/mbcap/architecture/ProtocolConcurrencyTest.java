package org.mbcap.architecture;

import static org.assertj.core.api.Assertions.assertThatCode;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import org.junit.jupiter.api.Test;
import org.mbcap.protocol.ConcurrencyFixtures;
import org.mbcap.protocol.Figure2;
import org.mbcap.protocol.Stage;

/** The rule that keeps org.mbcap.protocol free of concurrency can fail, once per kind. */
class ProtocolConcurrencyTest {

    @Test
    void failsOnASynchronizedBlock() {
        assertFails(ConcurrencyFixtures.Block.class, "Block.count> has a synchronized block");
    }

    @Test
    void failsOnASynchronizedMethod() {
        assertFails(ConcurrencyFixtures.Method.class, "Method.count()> is synchronized");
    }

    @Test
    void failsOnAnAtomic() {
        assertFails(ConcurrencyFixtures.Atomic.class, "java.util.concurrent.atomic.AtomicLong");
    }

    @Test
    void failsOnAVolatileField() {
        assertFails(ConcurrencyFixtures.Volatile.class, "Volatile.n> is volatile");
    }

    @Test
    void failsOnAThread() {
        assertFails(ConcurrencyFixtures.Threaded.class, "java.lang.Thread");
    }

    @Test
    void passesOnTheRulesOfFigure2() {
        JavaClasses rules = new ClassFileImporter().importClasses(Figure2.class, Stage.class);
        assertThatCode(() -> ProtocolConcurrency.RULE.check(rules)).doesNotThrowAnyException();
    }

    private static void assertFails(Class<?> violation, String why) {
        JavaClasses one = new ClassFileImporter().importClasses(violation);
        assertThatThrownBy(() -> ProtocolConcurrency.RULE.check(one))
                .isInstanceOf(AssertionError.class).hasMessageContaining(why);
    }
}
