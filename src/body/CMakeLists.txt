# body: the interface learners use; knows nothing of MuJoCo or OpenCV.
ontogeny_library(ontogeny_body
  SOURCES motion.cc
  PUBLIC_LIBS Eigen3::Eigen)
