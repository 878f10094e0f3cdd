"""What ParaView runs (paraview --script=gui_main.py): the test script named
by ARM_SCRIPT. A test script ends ParaView itself (gui_support.run); this
wrapper ends it too when the script fails before that (a syntax error, an
import that fails), so a broken script fails at once instead of leaving the
GUI open until the runner's timeout."""
import os
import runpy
import traceback


def fail(message):
    with open(os.environ["ARM_RESULT"], "a") as result:
        result.write("FAIL: %s\nFAIL\n" % message)
    os._exit(1)


try:
    runpy.run_path(os.environ["ARM_SCRIPT"], run_name="__main__")
except BaseException:  # noqa: BLE001 - any way out of the script is a failure here
    fail("%s raised before it gave a verdict:\n%s" % (os.environ["ARM_SCRIPT"],
                                                      traceback.format_exc()))
fail("%s ended without a verdict (it must end with gui_support.run)" % os.environ["ARM_SCRIPT"])
