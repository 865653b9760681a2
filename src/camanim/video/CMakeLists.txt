# Video files: ffmpeg run as a process on a rendered image sequence.
target_sources(camanim_core PRIVATE program.cpp video_encode.cpp)
