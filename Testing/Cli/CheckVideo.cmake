# Checks an MP4 that deformcast render --animation made, through ffprobe (it
# comes with ffmpeg): an MP4 container holding one H.264 video stream of
# FRAMES frames of WIDTH x HEIGHT, playable where players expect yuv420p.
foreach (required VIDEO FRAMES WIDTH HEIGHT)
  if (NOT DEFINED ${required})
    message(FATAL_ERROR "CheckVideo.cmake needs -D${required}=...")
  endif ()
endforeach ()
execute_process(
  COMMAND ffprobe -v error -count_frames -select_streams v:0
    -show_entries format=format_name:stream=codec_name,pix_fmt,width,height,nb_read_frames
    -of default=noprint_wrappers=1 "${VIDEO}"
  RESULT_VARIABLE status OUTPUT_VARIABLE probed ERROR_VARIABLE errors)
if (NOT status EQUAL 0)
  message(FATAL_ERROR "ffprobe could not read '${VIDEO}': ${errors}")
endif ()
foreach (expected "format_name=mov,mp4" "codec_name=h264" "pix_fmt=yuv420p" "width=${WIDTH}"
    "height=${HEIGHT}" "nb_read_frames=${FRAMES}")
  string(FIND "${probed}" "${expected}" at)
  if (at EQUAL -1)
    message(FATAL_ERROR "'${VIDEO}': expected ${expected}, ffprobe says:\n${probed}")
  endif ()
endforeach ()
message(STATUS "'${VIDEO}': ${probed}")
