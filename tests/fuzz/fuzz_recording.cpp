// Fuzz target: the recording reader (Recording::parse, what the workbench opens with
// hexafly FILE.hxrec, File > Open recording and a drop). A recording that opens is also used
// as the replay uses it: every frame decoded, the iterations and events walked, a few seeks.
#include "physics/recording/recording_reader.h"
#include "tests/fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const hexafly::Recording r = hexafly::Recording::parse(hexafly::fuzz::text(data, size), "fuzz.hxrec");
        hexafly::SimSnapshot s;
        hexafly::SimSample smp;
        int iterations = 0;
        for (std::size_t f = 0; f < r.frames(); ++f)
            r.frame(f, &s, &smp, &iterations);
        for (double t : {-1.0, 0.0, r.endTime() / 2, r.endTime(), 1e12}) {
            const std::size_t f = r.frameAt(t);
            if (f < r.frames())
                r.frame(f, &s, &smp, &iterations);
            (void)r.iterationsAt(t);
        }
        std::size_t text = 0;
        for (const hexafly::RecordedEvent& e : r.events())
            text += e.text.size();
        (void)text;
        (void)r.title();
    } catch (const hexafly::RecordingFileError&) {
    }
    return 0;
}
