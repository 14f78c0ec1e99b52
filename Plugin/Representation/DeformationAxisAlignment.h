// A distributed piece on the same points without a flipping direction
// matrix: VTK's ray caster crops a volume in its frame only without one.
#ifndef DeformationAxisAlignment_h
#define DeformationAxisAlignment_h

class vtkImageData;

namespace deformcast
{
/**
 * Where @a image's direction matrix only flips axes (a signed identity, as
 * NIfTI's RAS files have in LPS), make @a image the same points with the
 * identity matrix: each flipped axis's extent negated, its arrays' order
 * reversed along it. True when @a image has the identity matrix now; false,
 * @a image unchanged, for a rotation or a permutation.
 */
bool AlignFlippedAxes(vtkImageData* image);
}

#endif
