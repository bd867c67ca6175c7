# Extreme input (issue 8): a very worn measured wheel on every wheelset — Car7813_0001r.whl of the
# CONTACT testbank (shared/reference/measured; MiniProf 2020 header), the most worn of the four
# freight-car wheels there (qR 7.6 mm, Sd 29.6 mm, hollow tread) — on the R 100 m curve. The test
# writes the profile path (from RW_SHARED_DIR) into a case that includes this one.
include: ../../../missions/cases/metro-r100.yaml
name: extreme-worn-measured
