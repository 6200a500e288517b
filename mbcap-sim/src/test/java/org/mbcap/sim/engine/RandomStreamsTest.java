package org.mbcap.sim.engine;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class RandomStreamsTest {

    private static long[] draw(RandomStreams s, String name, long id) {
        var g = s.stream(name, id);
        return new long[] {g.nextLong(), g.nextLong(), g.nextLong()};
    }

    @Test
    void aStreamIsTheSameForTheSameSeedNameAndId() {
        assertThat(draw(new RandomStreams(5), "gps", 3)).isEqualTo(draw(new RandomStreams(5),
                "gps", 3));
    }

    @Test
    void seedNameAndIdEachGiveAnotherStream() {
        long[] base = draw(new RandomStreams(5), "gps", 3);
        assertThat(draw(new RandomStreams(6), "gps", 3)).isNotEqualTo(base);
        assertThat(draw(new RandomStreams(5), "wind", 3)).isNotEqualTo(base);
        assertThat(draw(new RandomStreams(5), "gps", 4)).isNotEqualTo(base);
    }

    @Test
    void knownFirstValueGuardsAgainstAccidentalChanges() {
        // If this changes, every recorded seed reproduces another run: do not change it.
        assertThat(new RandomStreams(1).stream("fleet").nextLong())
                .isEqualTo(733_991_297_128_073_161L);
        assertThat(new RandomStreams(1).stream("fleet", 0).nextInt(1000))
                .isEqualTo(new RandomStreams(1).stream("fleet").nextInt(1000));
    }
}
